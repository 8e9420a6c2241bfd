rules:
  - id: test/overlap
    phase: builtins
    scope: device
    status: supported
    description: overlaps builtins/thread-idx on 'threadIdx.x'
    pattern: '\bint\s+i\s*=\s*threadIdx'
    replace: 'int i = LOCAL'
