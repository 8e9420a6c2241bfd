base: &base
  phase: builtins
  scope: device
  status: supported
rules:
  - <<: *base
    id: a/b
    description: merge key
    pattern: 'x'
    replace: 'y'
  - &r { id: a/c, phase: builtins, scope: all, status: supported, description: d, pattern: 'q', replace: '$$' }
  - *r
  - ? [complex, key]
    : value
  - !!binary aGVsbG8=
