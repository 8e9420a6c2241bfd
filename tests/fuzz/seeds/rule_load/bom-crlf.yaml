rules:
  - id: a/b
    phase: builtins
