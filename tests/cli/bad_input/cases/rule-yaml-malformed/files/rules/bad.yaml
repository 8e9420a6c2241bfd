rules:
  - id: test/bad
    phase: builtins
    scope: device
    pattern: "unterminated
    replace: x
