# A deliberately wrong rule (verify's mutation test): threadIdx.x read as the y axis. It runs in
# the qualifiers phase, before the real builtins rule can see threadIdx.x.
rules:
  - id: mutation/thread-idx-axis
    phase: qualifiers
    scope: device
    status: supported
    description: 'WRONG on purpose: threadIdx.x -> get_local_id(1)'
    pattern: '\bthreadIdx\s*\.\s*x\b'
    replace: 'get_local_id(1)'
    examples:
      - input: "tx = threadIdx.x;"
        expect: "tx = get_local_id(1);"
