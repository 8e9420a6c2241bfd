rules:
  - id: libraries/cublas
    phase: report
    scope: host
    status: unsupported
    description: cuBLAS calls (cublasSgemm, cublasZgemm, cublasCreate, getCublasGlobalHandle, cublasCheck) are reported
    pattern: '\b(?P<f>cublas[A-Z]\w*|getCublasGlobalHandle|cublasCheck)\s*\('
    message: 'cuBLAS call is not translated (unsupported library use)'
    hint: replace it by a CPU BLAS call on host data, or regenerate without the cuBLAS option
    code: GC2CL-W211
    examples:
      - input: "cublasCheck(cublasDgemm(getCublasGlobalHandle(), CUBLAS_OP_N, CUBLAS_OP_N, 3, 3, 3, &alpha1, (double *)&(*gpu_a)[0], 3, (double *)&(*gpu_b)[0], 3, &beta1, (double *)&(*gpu_c)[0], 3), __FILE__, __LINE__);"
        expect: "cublasCheck(cublasDgemm(getCublasGlobalHandle(), CUBLAS_OP_N, CUBLAS_OP_N, 3, 3, 3, &alpha1, (double *)&(*gpu_a)[0], 3, (double *)&(*gpu_b)[0], 3, &beta1, (double *)&(*gpu_c)[0], 3), __FILE__, __LINE__);"
    untouched:
      - "// cublasSgemm(handle, ...)"
      - "int cublas_count = 0;"
      - "printf(\"cublasSgemm(\");"
  - id: libraries/cusolver
    phase: report
    scope: host
    status: unsupported
    description: cuSOLVER calls (getrf/getrs/potrf/ormqr, bufferSize, cusolverInitWorkspace, cusolverCheck) are reported
    pattern: '\b(?P<f>cusolver[A-Z]\w*|cusolverInitWorkspace|cusolverCheck|getCusolverGlobalHandle)\s*\('
    message: 'cuSOLVER call is not translated (unsupported library use)'
    hint: solve on the host with LAPACK(E), or regenerate without cuSOLVER
    code: GC2CL-W212
    examples:
      - input: "cusolverCheck(cusolverDnDgetrf(getCusolverGlobalHandle(), 4, 4, (double *)&(*gpu_A)[0], 4, (double *)cusolverWorkspaceBuff, &(*gpu_ipiv)[0], gpu_info), __FILE__, __LINE__);"
        expect: "cusolverCheck(cusolverDnDgetrf(getCusolverGlobalHandle(), 4, 4, (double *)&(*gpu_A)[0], 4, (double *)cusolverWorkspaceBuff, &(*gpu_ipiv)[0], gpu_info), __FILE__, __LINE__);"
    untouched:
      - "/* cusolverDnDgetrf(h) */"
      - "int cusolver_ok;"
  - id: libraries/cufft
    phase: report
    scope: host
    status: unsupported
    description: cuFFT calls (cufftExec*, cufftPlanMany, cufftEnsureInitialization, acquireCUFFTPlan) are reported
    pattern: '\b(?P<f>cufft[A-Z]\w*|cufftEnsureInitialization|acquireCUFFTPlan)\s*\('
    message: 'cuFFT call is not translated (unsupported library use)'
    hint: use an FFT library for OpenCL (clFFT/VkFFT) or the host
    code: GC2CL-W213
    examples:
      - input: "cufftExecZ2Z(*cufftEnsureInitialization(8, 1, 1, 8, CUFFT_Z2Z), (cufftDoubleComplex *)&(*gpu_x)[0], (cufftDoubleComplex *)&(*gpu_y)[0], CUFFT_FORWARD);"
        expect: "cufftExecZ2Z(*cufftEnsureInitialization(8, 1, 1, 8, CUFFT_Z2Z), (cufftDoubleComplex *)&(*gpu_x)[0], (cufftDoubleComplex *)&(*gpu_y)[0], CUFFT_FORWARD);"
    untouched:
      - "// cufftExecC2C(plan, a, b, CUFFT_FORWARD)"
      - "int mycufftExec(int);"
  - id: libraries/streams-events
    phase: report
    scope: host
    status: unsupported
    description: 'the CUDA stream/event calls helper_runtime does not emulate (callbacks, graph capture, priorities, host functions) are reported; cudaStream*/cudaEvent* creation, record, synchronize, query, elapsed time and the Async copies run on the one in-order queue'
    note: GPU Coder never generates streams or events; they come from author-added timing code
    pattern: '\b(?P<f>cudaStream(?:AddCallback|AttachMemAsync|BeginCapture|EndCapture|IsCapturing|GetPriority|GetFlags|CreateWithPriority)|cudaEventRecordWithFlags|cudaGraph[A-Z]\w*|cudaLaunchHostFunc)\s*\('
    message: 'CUDA stream/event call is not emulated'
    hint: the runtime has one in-order queue; time with cudaEventRecord/cudaEventElapsedTime or GC2CL_PROFILE=1
    code: GC2CL-W214
    examples:
      - input: "cudaStreamAddCallback(s, cb, nullptr, 0);"
        expect: "cudaStreamAddCallback(s, cb, nullptr, 0);"
      - input: "cudaGraphLaunch(g, s);"
        expect: "cudaGraphLaunch(g, s);"
    untouched:
      - "cudaEventRecord(start, 0);"
      - "cudaStreamCreate(&s);"
      - "cudaEventElapsedTime(&ms, start, stop);"
      - "// cudaStreamAddCallback(s)"
  - id: libraries/half-host
    phase: report
    scope: host
    status: unsupported
    description: half precision (__half, emxArray___half, rtwhalf) in host code is reported
    pattern: '\b(?P<t>__half2?|emxArray___half|rtwhalf)\b'
    message: 'half precision is not translated'
    hint: generate single precision from the model
    code: GC2CL-W215
    examples:
      - input: "__half x;"
        expect: "__half x;"
    untouched:
      - "// __half"
      - "int my__half;"
