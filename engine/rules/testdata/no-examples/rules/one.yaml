rules:
  - id: test/untested
    phase: p
    scope: all
    status: supported
    description: a rule nobody tested
    pattern: '\bfoo\b'
    replace: 'bar'
