rules:
  - id: test/bad-regex
    phase: builtins
    scope: device
    status: supported
    description: an unbalanced group
    pattern: '\bfoo\s*(bar'
    replace: 'baz'
