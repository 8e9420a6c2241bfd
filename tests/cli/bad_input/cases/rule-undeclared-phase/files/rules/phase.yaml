rules:
  - id: test/phase
    phase: no-such-phase
    scope: device
    status: supported
    description: undeclared phase
    pattern: '\bfoo\b'
    replace: 'bar'
