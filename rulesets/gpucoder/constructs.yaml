# Constructs handled by the translator's generators (engine/translate), not by rules: the data the
# supported-constructs table (docs/supported-constructs.md) takes beside the rules' status fields.
# Not a rule file (it lives outside rule_dirs); tools/gen-supported-table reads it.
constructs:
  - id: generator/kernel-definitions
    area: kernels
    status: supported
    description: 'static __global__ __launch_bounds__(B, 1) void K(params) definitions -> __kernel void K(params); prototypes dropped'
  - id: generator/reqd-work-group-size
    area: kernels
    status: supported
    description: '__attribute__((reqd_work_group_size(bx, by, bz))) only when every launch of the kernel in the TU uses the same literal block'
  - id: generator/kernel-parameters
    area: kernels
    status: supported
    description: 'pointer, sized (T x[N]) and unsized (T x[]) array parameters -> __global [const] T *x; scalars by value; boolean_T/bool -> uchar; long long/size_t -> long/ulong'
  - id: generator/multi-dim-array-parameters
    area: kernels
    status: unsupported
    description: 'multi-dimensional array parameters (T x[A][B]) are reported'
  - id: generator/reference-parameters
    area: kernels
    status: unsupported
    description: 'C++ reference parameters of kernels and helpers are reported'
  - id: generator/kernel-overloads
    area: kernels
    status: supported
    description: 'overloaded kernels renamed K, K_1, K_2 ...; each launch resolved by its argument count (ambiguous ones reported)'
  - id: generator/device-helpers
    area: device functions
    status: supported
    description: 'static [__inline__] __device__ helpers: qualifiers removed, prototypes kept, pointer parameters __global; overloads kept with __attribute__((overloadable)); a helper called with pointers into __shared__ tiles, per-thread arrays, scalars or __constant__ tables gets one clone per combination of address spaces its calls use (H_as_lp ...), calls renamed, followed through helpers calling helpers (overloaded helpers are not cloned: such a call is reported)'
  - id: generator/external-helpers
    area: device functions
    status: supported
    description: "__device__ helpers another TU of the export defines (relocatable device code, e.g. GPU Coder's reduce_codegen.cu with coder::gpucoder::internal::minFunc_device): each .cl gets a copy of the ones its device code calls, and of those they call, prototypes first and definitions at the end"
  - id: generator/host-device-functions
    area: device functions
    status: supported
    description: '__host__ __device__ functions copied into the .cl and kept on the host'
  - id: generator/shared-hoist
    area: memory
    status: supported
    description: '__shared__ arrays declared in nested blocks hoisted to kernel scope (OpenCL requires __local at kernel scope); __shared__ inside helpers reported'
  - id: generator/local-pointers
    area: memory
    status: supported
    description: 'pointer locals into __shared__ tiles (p = (T *)tile; p = &tile[i]; q = p + k), and the casts applied to them or to the tiles (*(float4 *)&p[i]), declared and cast __local; the address-space rules give every other device pointer __global'
  - id: generator/half-storage
    area: device functions
    status: supported
    description: "half precision kernels (__half / real16_T buffers, emxArray___half by value, __half locals, static_cast<__half>) on every target as half storage with float arithmetic (OpenCL C 1.2 core vload_half / vstore_half_rte; no cl_khr_fp16 needed): reads exact, each store and each assignment to a half local rounded once to nearest even from its source type, as CUDA's conversions; one +, -, *, / gives CUDA's half result, longer expressions skip CUDA's rounding of the intermediates. Half scalar kernel arguments, half2 vectors and other uses of a half buffer are reported. Host code compiles against helper_runtime's cuda_fp16.h. Native half arithmetic on cl_khr_fp16 targets is not used"
  - id: generator/warp-reduction
    area: device functions
    status: supported
    description: "GPU Coder's warp reductions (shflDown1/shflDown2, threadGroupReduction, workGroupReduction; sum/min/max/any of any scalar up to 8 bytes; the copies Stateflow emits with a chart prefix on every helper, parameter and local, c5_workGroupReduction(c5_val, ...), too) and, called directly by a kernel, __ballot_sync, __shfl_sync / __shfl_up_sync / __shfl_down_sync / __shfl_xor_sync (with width), __any_sync, __all_sync, __activemask and __syncwarp -> OpenCL C 1.2 on every target: CUDA's 32-lane warps over consecutive work-items, each shuffle tree as five uniform rounds over kernel-scope __local lanes, the per-warp partials hoisted from __shared__ to kernel scope, the second tree run by every warp (warp 0's kept), votes through __local memory (gc2cl_ballot); CUDA's combine order, partial warps and work-group sizes that are not multiples of 32 give CUDA's result. A call not every work-item reaches (under if, in loops whose head names more than its own variable and literals, after a return, as an operand of ?: && ||), primitives inside other helpers and templates that differ from GPU Coder's are reported. Sub-group built-ins (cl_khr_subgroups) are not used"
  - id: generator/constant-memory
    area: memory
    status: supported
    description: '__constant__ tables with an initialiser -> program-scope __constant; tables filled by cudaMemcpyToSymbol -> extra __constant T * kernel argument bound to the named symbol buffer; a __device__ helper reading such a table takes it as a `__constant T *NAME` parameter, as does every helper on a call path to it, each call passes it on, and a kernel calling them takes the table as an argument'
  - id: generator/device-globals
    area: memory
    status: supported
    description: 'file-scope __device__ variables without an initialiser -> named __global symbol buffers (zero-filled, cudaMemcpyToSymbol / cudaMemcpyFromSymbol by name), taken as a kernel argument and threaded through the helpers that use them; a non-array one is reached as (*NAME) / NAME->member. Reported: initialised __device__ variables, file-scope __shared__, and types whose layout gc2cl cannot reproduce (unknown member types, pointers, bool)'
  - id: generator/emx-flatten
    area: structs
    status: supported
    description: 'emxArray structs passed by value (R2021b+): only NAME.data crosses, as __global T *NAME_data; the element type is read from the struct''s definition, so Simulink ERT''s model-suffixed names (emxArray_real32_T_model_T) work too; any other member use reported'
  - id: generator/coder-array
    area: structs
    status: supported
    description: 'coder::gpu_array<T, N> / coder::array<T, N> kernel parameters by value (R2023b+): __global T *NAME_data plus N sizes const int NAME_size0..; NAME[i] -> NAME_data[i], NAME.size(k) -> NAME_sizek (k a literal), NAME.data(), NAME.numel(); launches pass data() and size(k). Host code compiles against the export''s coder_array.h or helper_runtime''s coder_array.h / coder_gpu_array.h (set_size from sizes or &cpu, arrayCopyCpuToGpu / arrayCopyGpuToCpu, memory through the pointer table). Other member calls in device code reported'
  - id: generator/emx-device-pointer
    area: structs
    status: supported
    description: 'pointers to device-resident emxArray structs (R2019b): NAME->data and NAME->size become two __global buffers, read from the device struct at launch (gc2cl::resident_emx_data/_size); other members reported'
  - id: generator/struct-by-value
    area: structs
    status: supported
    description: 'structs without pointers passed by value (struct0_T, creal_T): type inlined into the .cl from the TU or its headers'
  - id: generator/device-types
    area: structs
    status: supported
    description: 'struct types device code uses, found in the TU or the export headers it includes (*_types.h), emitted into the .cl'
  - id: generator/launch
    area: launches
    status: supported
    description: 'K<<<grid, block>>>(args); -> gc2cl::launch(...) in place (guards, loops, branches kept; line count kept where it fits): literal dim3, grid/block variables, bare integers, 2-D configs'
  - id: generator/launch-arguments
    area: launches
    status: supported
    description: 'launch arguments *gpu_x, gpu_s, &(*gpu_y)[k], *(T(*)[N]) &(*gpu_y)[off], *chartInstance->c_gpu_x, SD->f0.gpu_x, expressions'
  - id: generator/launch-shared-stream
    area: launches
    status: unsupported
    description: 'a dynamic shared-memory size or a stream in the launch configuration is reported'
  - id: generator/dynamic-parallelism
    area: launches
    status: unsupported
    description: 'launches from device code are reported'
  - id: generator/arg-packing
    area: packing
    status: supported
    description: 'scalar parameters packed into one struct (same layout in .cl and .cpp, sorted by alignment, explicit padding, size checks both sides) per the target policy never | over_limit | always'
  - id: generator/target-capabilities
    area: targets
    status: supported
    description: 'doubles and 64-bit integers in kernels flagged on targets without fp64 / int64 (GC2CL-W401/W402)'
  - id: generator/host-document
    area: host
    status: supported
    description: 'kernels, helpers, prototypes and device globals removed from the host .cpp; #include "opencl_helper.h" added (nvcc includes cuda_runtime.h implicitly); the program reference gc2cl_program placed after the includes'
  - id: generator/runtime-api
    area: host
    status: supported
    description: 'cudaMalloc/cudaMemcpy/cudaFree, mwCudaMalloc, cudaGetLastError, checkCudaError, CUDACHECK, raiseCudaError, dirty/outdated flags, mwGetLaunchParameters* unchanged (helper_runtime emulation)'
  - id: generator/kernel-downgrade
    area: reporting
    status: supported
    description: 'a kernel whose device code (or a helper it calls) still holds an unsupported construct after the rule phases is reported unsupported and cut from the .cl'
  - id: generator/build-isolation
    area: reporting
    status: supported
    description: 'verification (default): when a .cl fails to build, the kernels and helpers the build errors fall in are cut with every caller and the file rebuilt (one build per round; each kernel alone as the fallback); cut kernels are reported unsupported, launches stubbed (engine/translate/build_isolation.h)'
  - id: generator/device-type-closure
    area: structs
    status: supported
    description: 'the .cl gets every struct, typedef alias (typedef sHASH struct_T; typedef struct X_tag X) and file-scope macro (rt_defines.h RT_PI, chart-header sizes) its kernels and helpers use, from the TU or the headers it includes, closed over what those use; rtwtypes/tmwtypes come from gc2cl_device.h'
  - id: generator/mathworks-runtime
    area: reporting
    status: partial
    description: 'MathWorks runtime files in the export (MW*.cu/.cpp/.hpp/.h) are replaced by helper_runtime headers of the same name (launch utilities, memory manager, error codes) or, for libraries gc2cl does not map (deep-learning layers, Thrust sorts), copied unchanged and reported (W066)'
