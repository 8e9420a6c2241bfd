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
      - input: 'int i = threadIdx.x + threadIdx.y;'
        expect: 'int i = get_local_id(0) + get_local_id(1);'
    untouched:
      - '// threadIdx.x in a comment'
      - 'printf("threadIdx.x");'
      - 'int mythreadIdx_x;'
  - id: builtins/syncthreads
    phase: builtins
    scope: device
    status: supported
    description: __syncthreads() -> barrier(CLK_LOCAL_MEM_FENCE)
    pattern: '\b__syncthreads\s*\(\s*\)'
    replace: 'barrier(CLK_LOCAL_MEM_FENCE)'
    examples:
      - input: "__syncthreads ( );"
        expect: "barrier(CLK_LOCAL_MEM_FENCE);"
    untouched:
      - '/* __syncthreads() */'
