rules:
  - id: test/bad
    phase: builtins
   scope: device
    status: supported
