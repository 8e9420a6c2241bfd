rules:
  - id: builtins/thread-idx
    phase: builtins
    scope: device
    status: supported
    description: threadIdx.x/y/z -> get_local_id(0/1/2)
    pattern: '\bthreadIdx\.${axis}\b'
    replace: 'get_local_id(${axis|dim})'
    maps:
      dim: {x: "0", y: "1", z: "2"}
    examples:
      - input: 'int i = threadIdx.x;'
        expect: 'int i = get_local_id(0);'
    untouched:
      - '// threadIdx.x in a comment'
