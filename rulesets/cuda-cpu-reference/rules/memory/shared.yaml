rules:
  - id: memory/shared
    phase: memory
    scope: all
    status: supported
    description: '__shared__ T x[N]; -> static T x[N]; (one copy, shared by the block''s threads)'
    note: blocks run one after the other on one OS thread, so a function-scope static is exactly the block's shared memory; CUDA leaves shared memory uninitialised, so reusing it across blocks changes nothing a correct kernel can see. extern (dynamic) shared memory is not emulated and fails the reference build
    pattern: '\b__shared__\b'
    replace: 'static'
    examples:
      - input: "  __shared__ real_T red[32];"
        expect: "  static real_T red[32];"
    untouched:
      - "// __shared__ memory"
      - "x = my__shared__;"
