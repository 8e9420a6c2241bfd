rules:
  - id: builtins/thread-idx
    phase: builtins
    scope: device
    status: supported
    description: a user's duplicate
    pattern: 'threadIdx'
    replace: 'x'
