rules:
  - id: qualifiers/global
    phase: qualifiers
    scope: device
    status: supported
    description: __global__ -> __kernel
    pattern: '\b__global__\s+'
    replace: '__kernel '
  - id: qualifiers/launch-bounds
    phase: qualifiers
    scope: device
    status: supported
    description: drop __launch_bounds__(...)
    pattern: '\b__launch_bounds__\s*${lb:parens}'
    replace: ''
  - id: builtins/thread-idx
    phase: builtins
    scope: device
    status: supported
    description: threadIdx.x/y/z -> get_local_id(0/1/2)
    pattern: '\bthreadIdx\.${axis}\b'
    replace: 'get_local_id(${axis|dim})'
    maps:
      dim: {x: "0", y: "1", z: "2"}
  - id: builtins/block-idx
    phase: builtins
    scope: device
    status: supported
    description: blockIdx.x -> get_group_id(0), only x/y/z
    pattern: '\bblockIdx\.${axis}'
    replace: 'get_group_id(${axis|dim})'
    where:
      axis: {matches: '[xyz]'}
    maps:
      dim: {x: "0", y: "1", z: "2"}
  - id: builtins/sync
    phase: builtins
    scope: device
    status: supported
    description: __syncthreads() inside kernels
    pattern: '\b__syncthreads\s*\(\s*\)'
    replace: 'barrier(CLK_LOCAL_MEM_FENCE)'
    inside: kernel
  - id: builtins/overlapper
    phase: builtins
    scope: device
    status: partial
    description: overlaps builtins/thread-idx on purpose when both match
    pattern: '\bidx\s*=\s*threadIdx'
    replace: 'idx = T'
  - id: report/shfl
    phase: report
    scope: device
    status: unsupported
    description: warp shuffles
    pattern: '\b__shfl\w*\s*${args:parens}'
    message: warp shuffle has no OpenCL 1.2 equivalent
    hint: use local memory
    code: GC2CL-W201
