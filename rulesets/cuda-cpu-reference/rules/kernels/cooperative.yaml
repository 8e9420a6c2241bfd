rules:
  - id: kernels/cooperative
    phase: kernels
    scope: all
    status: supported
    description: 'a kernel that calls __syncthreads or a warp primitive is marked GC2CL_REF_COOPERATIVE(name): its blocks run as fibers'
    note: the other kernels run their threads in a plain loop, where a barrier fails loudly. A barrier inside a __device__ helper is seen only when the kernel calls a helper named here (GPU Coder's reduction helpers, b_/c_ prefixed ones included); add a name to the list for another
    pattern: '\b__global__\s+(?P<head>(?:__launch_bounds__\s*\([^()]*\)\s*)?void\s+(?:__launch_bounds__\s*\([^()]*\)\s*)?)${name}\s*${params:parens}\s*${body:braces}'
    where:
      body: {matches: '(?s).*\b(__syncthreads\w*|__syncwarp|__shfl\w*|__ballot_sync|__any_sync|__all_sync|__activemask|\w*workGroupReduction|\w*threadGroupReduction)\b.*'}
    replace: "__global__ ${head}${name}(${params})\n{${body}}\nGC2CL_REF_COOPERATIVE(${name})"
    examples:
      - input: "static __global__ __launch_bounds__(256, 1) void k(real_T *x)\n{\n  x[0] = 1.0;\n  __syncthreads();\n}\n"
        expect: "static __global__ __launch_bounds__(256, 1) void k(real_T *x)\n{\n  x[0] = 1.0;\n  __syncthreads();\n}\nGC2CL_REF_COOPERATIVE(k)\n"
      - input: "__global__ void r(real_T *x)\n{\n  x[0] = workGroupReduction(x[0], 0U, 0U);\n}"
        expect: "__global__ void r(real_T *x)\n{\n  x[0] = workGroupReduction(x[0], 0U, 0U);\n}\nGC2CL_REF_COOPERATIVE(r)"
      - input: "__global__ void s(uint32_T *x)\n{\n  x[0] = b_workGroupReduction(x[0], 0U, 0U);\n}"
        expect: "__global__ void s(uint32_T *x)\n{\n  x[0] = b_workGroupReduction(x[0], 0U, 0U);\n}\nGC2CL_REF_COOPERATIVE(s)"
    untouched:
      - "static __global__ void k(real_T *x)\n{\n  x[0] = 1.0;\n}\n"
      - "static __global__ void k(real_T *x);\n"
      - "__device__ void h()\n{\n  __syncthreads();\n}\n"
