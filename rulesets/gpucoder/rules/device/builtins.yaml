rules:
  - id: builtins/thread-idx
    phase: builtins
    scope: device
    status: supported
    description: threadIdx.x/y/z -> ((uint)get_local_id(0/1/2)) (CUDA's unsigned int kept)
    pattern: '\bthreadIdx\s*\.\s*${axis}\b'
    replace: '((uint)get_local_id(${axis|dim}))'
    maps:
      dim: {x: "0", y: "1", z: "2"}
    examples:
      - input: "i = threadIdx.x + threadIdx.y * blockDim_x;"
        expect: "i = ((uint)get_local_id(0)) + ((uint)get_local_id(1)) * blockDim_x;"
    untouched:
      - "// threadIdx.x in a comment"
      - "printf(\"threadIdx.x\");"
      - "int mythreadIdx_x;"
  - id: builtins/block-idx
    phase: builtins
    scope: device
    status: supported
    description: blockIdx.x/y/z -> ((uint)gc2cl_group_id(0/1/2)) (cluster-aware get_group_id)
    note: gc2cl_group_id equals get_group_id unless the runtime spreads a launch over sub-devices
    pattern: '\bblockIdx\s*\.\s*${axis}\b'
    replace: '((uint)gc2cl_group_id(${axis|dim}))'
    maps:
      dim: {x: "0", y: "1", z: "2"}
    examples:
      - input: "j = blockIdx.y;"
        expect: "j = ((uint)gc2cl_group_id(1));"
    untouched:
      - "/* blockIdx.x */"
      - "int blockIdx_x;"
  - id: builtins/block-dim
    phase: builtins
    scope: device
    status: supported
    description: blockDim.x/y/z -> ((uint)get_local_size(0/1/2))
    pattern: '\bblockDim\s*\.\s*${axis}\b'
    replace: '((uint)get_local_size(${axis|dim}))'
    maps:
      dim: {x: "0", y: "1", z: "2"}
    examples:
      - input: "k = blockDim.x * blockIdx_x;"
        expect: "k = ((uint)get_local_size(0)) * blockIdx_x;"
    untouched:
      - "// blockDim.x"
      - "int myblockDim;"
  - id: builtins/grid-dim
    phase: builtins
    scope: device
    status: supported
    description: gridDim.x/y/z -> ((uint)gc2cl_num_groups(0/1/2)) (cluster-aware get_num_groups)
    pattern: '\bgridDim\s*\.\s*${axis}\b'
    replace: '((uint)gc2cl_num_groups(${axis|dim}))'
    maps:
      dim: {x: "0", y: "1", z: "2"}
    examples:
      - input: "n = gridDim.z;"
        expect: "n = ((uint)gc2cl_num_groups(2));"
    untouched:
      - "// gridDim.x"
      - "int gridDims;"
  - id: builtins/syncthreads
    phase: builtins
    scope: device
    status: supported
    description: __syncthreads() -> barrier(CLK_LOCAL_MEM_FENCE | CLK_GLOBAL_MEM_FENCE)
    pattern: '\b__syncthreads\s*\(\s*\)'
    replace: 'barrier(CLK_LOCAL_MEM_FENCE | CLK_GLOBAL_MEM_FENCE)'
    examples:
      - input: "__syncthreads ( );"
        expect: "barrier(CLK_LOCAL_MEM_FENCE | CLK_GLOBAL_MEM_FENCE);"
    untouched:
      - "/* __syncthreads() */"
      - "my__syncthreads();"
  - id: builtins/threadfence
    phase: builtins
    scope: device
    status: supported
    description: __threadfence() / __threadfence_block() -> mem_fence(...)
    pattern: '\b(?P<f>__threadfence|__threadfence_block)\s*\(\s*\)'
    replace: 'mem_fence(${f|fence})'
    maps:
      fence: {__threadfence: "CLK_GLOBAL_MEM_FENCE", __threadfence_block: "CLK_LOCAL_MEM_FENCE | CLK_GLOBAL_MEM_FENCE"}
    examples:
      - input: "__threadfence();"
        expect: "mem_fence(CLK_GLOBAL_MEM_FENCE);"
    untouched:
      - "// __threadfence()"
  - id: builtins/warp-size
    phase: builtins
    scope: device
    status: supported
    description: warpSize -> 32
    note: the translated warp primitives (gc2cl_ballot, GPU Coder's reduction helpers) emulate CUDA's 32-lane warps over consecutive work-items, on every device
    pattern: '\bwarpSize\b'
    replace: '32'
    examples:
      - input: "lane = thBlkId % warpSize;"
        expect: "lane = thBlkId % 32;"
    untouched:
      - "// warpSize"
      - "int mywarpSize;"
