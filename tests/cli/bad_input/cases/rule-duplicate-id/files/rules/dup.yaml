rules:
  - id: builtins/thread-idx
    phase: builtins
    scope: device
    status: supported
    description: same id as the ruleset's rule
    pattern: '\bblockIdx\.x\b'
    replace: 'get_group_id(0)'
