rules:
  - id: libraries/cublas
    phase: report
    scope: host
    status: partial
    description: cuBLAS calls run on CLBlast (gc2cl::blas); entry points outside the emulated set (batched, symmetric, legacy API, ...) are reported
    note: "emulated: handles, pointer modes, axpy/copy/swap/scal/dot/nrm2/asum/i?amax/i?amin, gemv, ger, gemm, trsm in S/D/C/Z; see helper_runtime/include/cublas_v2.h"
    pattern: '\b(?P<f>cublas[A-Z]\w*|getCublasGlobalHandle)\s*\('
    where:
      f: {not_matches: 'cublas(Create|Destroy|[GS]etPointerMode|GetStatusName|GetStatusString|GetErrorName|GetErrorString|EnsureInitialization|EnsureDestruction|Check|[SDCZ](axpy|copy|swap|scal|gemv|gemm|trsm)|I[sdcz]am(ax|in)|[SD]dot|[CZ]dot[uc]|[SD]nrm2|Scnrm2|Dznrm2|[SD]asum|Scasum|Dzasum|[SD]ger|[CZ]ger[uc])|getCublasGlobalHandle'}
    message: 'cuBLAS call is not emulated by gc2cl::blas'
    hint: call an emulated routine (see cublas_v2.h in helper_runtime/include), or compute it in a kernel
    code: GC2CL-W211
    examples:
      - input: "cublasCheck(cublasDsyrk(getCublasGlobalHandle(), CUBLAS_FILL_MODE_LOWER, CUBLAS_OP_N, 3, 3, &alpha1, (double *)&(*gpu_a)[0], 3, &beta1, (double *)&(*gpu_c)[0], 3), __FILE__, __LINE__);"
        expect: "cublasCheck(cublasDsyrk(getCublasGlobalHandle(), CUBLAS_FILL_MODE_LOWER, CUBLAS_OP_N, 3, 3, &alpha1, (double *)&(*gpu_a)[0], 3, &beta1, (double *)&(*gpu_c)[0], 3), __FILE__, __LINE__);"
      - input: "cublasSgemmBatched(h, CUBLAS_OP_N, CUBLAS_OP_N, 2, 2, 2, &a, A, 2, B, 2, &b, C, 2, 4);"
        expect: "cublasSgemmBatched(h, CUBLAS_OP_N, CUBLAS_OP_N, 2, 2, 2, &a, A, 2, B, 2, &b, C, 2, 4);"
    untouched:
      - "cublasCheck(cublasDgemm(getCublasGlobalHandle(), CUBLAS_OP_N, CUBLAS_OP_N, 3, 3, 3, &alpha1, (double *)&(*gpu_a)[0], 3, (double *)&(*gpu_b)[0], 3, &beta1, (double *)&(*gpu_c)[0], 3), __FILE__, __LINE__);"
      - "cublasEnsureInitialization(CUBLAS_POINTER_MODE_HOST);"
      - "cublasIsamin(getCublasGlobalHandle(), 8, (float *)&(*gpu_x)[0], 1, &idx);"
      - "// cublasSsyrk(handle, ...)"
      - "int cublas_count = 0;"
      - "printf(\"cublasSsyrk(\");"
  - id: libraries/cusolver
    phase: report
    scope: host
    status: partial
    description: cuSOLVER dense LU / Cholesky / QR calls run on host LAPACKE (gc2cl::solver); other cusolver entry points are reported
    note: "emulated: getrf/getrs/potrf/potrs/geqrf and their _bufferSize in S/D/C/Z, ormqr (S/D) and unmqr (C/Z), MWCUSOLVERUtils workspace; see helper_runtime/include/cusolverDn.h"
    pattern: '\b(?P<f>cusolver[A-Z]\w*|cusolverInitWorkspace|cusolverCheck|getCusolverGlobalHandle)\s*\('
    where:
      f: {not_matches: 'cusolverDn(Create|Destroy|[SDCZ](getrf|potrf|geqrf)(_bufferSize)?|[SD]ormqr(_bufferSize)?|[CZ]unmqr(_bufferSize)?|[SDCZ](getrs|potrs))|cusolver(EnsureInitialization|EnsureDestruction|InitWorkspace|DestroyWorkspace|Check|GetErrorName|GetErrorString)|getCu[sS]olverGlobalHandle'}
    message: 'cuSOLVER call is not emulated by gc2cl::solver'
    hint: use an emulated routine (see cusolverDn.h in helper_runtime/include), or solve on the host with LAPACKE
    code: GC2CL-W212
    examples:
      - input: "cusolverCheck(cusolverDnDsyevd(getCuSolverGlobalHandle(), CUSOLVER_EIG_MODE_VECTOR, CUBLAS_FILL_MODE_LOWER, 4, (double *)&(*gpu_A)[0], 4, (double *)&(*gpu_W)[0], (double *)getCuSolverWorkspaceBuff(), *getCuSolverWorkspaceReq(), gpu_info), __FILE__, __LINE__);"
        expect: "cusolverCheck(cusolverDnDsyevd(getCuSolverGlobalHandle(), CUSOLVER_EIG_MODE_VECTOR, CUBLAS_FILL_MODE_LOWER, 4, (double *)&(*gpu_A)[0], 4, (double *)&(*gpu_W)[0], (double *)getCuSolverWorkspaceBuff(), *getCuSolverWorkspaceReq(), gpu_info), __FILE__, __LINE__);"
      - input: "cusolverDnZungqr(h, 4, 4, 4, A, 4, tau, work, lwork, info);"
        expect: "cusolverDnZungqr(h, 4, 4, 4, A, 4, tau, work, lwork, info);"
      - input: "cusolverDnDgesvd(h, 'A', 'A', 4, 4, A, 4, S, U, 4, VT, 4, work, lwork, rwork, info);"
        expect: "cusolverDnDgesvd(h, 'A', 'A', 4, 4, A, 4, S, U, 4, VT, 4, work, lwork, rwork, info);"
    untouched:
      - "cusolverCheck(cusolverDnDgetrf(getCusolverGlobalHandle(), 4, 4, (double *)&(*gpu_A)[0], 4, (double *)cusolverWorkspaceBuff, &(*gpu_ipiv)[0], gpu_info), __FILE__, __LINE__);"
      - "cusolverDnSpotrf_bufferSize(getCuSolverGlobalHandle(), CUBLAS_FILL_MODE_UPPER, 5, (float *)&(*gpu_x)[0], 5, getCuSolverWorkspaceReq());"
      - "cusolverInitWorkspace();"
      - "cusolverCheck(cusolverDnZgetrf(getCuSolverGlobalHandle(), 4, 4, (cuDoubleComplex *)&(*gpu_A)[0], 4, (cuDoubleComplex *)getCuSolverWorkspaceBuff(), &(*gpu_ipiv)[0], gpu_info), __FILE__, __LINE__);"
      - "cusolverDnCunmqr(h, CUBLAS_SIDE_LEFT, CUBLAS_OP_C, 4, 1, 4, A, 4, tau, B, 4, work, lwork, info);"
      - "/* cusolverDnDgesvd(h) */"
      - "int cusolver_ok;"
  - id: libraries/cufft
    phase: report
    scope: host
    status: partial
    description: cuFFT plans and transforms run on clFFT (gc2cl::fft); other cufft entry points (cufftCreate/MakePlan*, callbacks, streams, cufftXt) are reported
    note: "emulated: cufftPlan1d/2d/3d/Many (packed and inembed layouts), all six cufftExec*, cufftDestroy, acquireCUFFTPlan; GPU Coder's own cufftEnsureInitialization is generated code over cufftPlanMany"
    pattern: '\b(?P<f>cufft[A-Z]\w*|acquireCUFFTPlan)\s*\('
    where:
      f: {not_matches: 'cufft(Plan1d|Plan2d|Plan3d|PlanMany|Destroy|Exec(C2C|Z2Z|R2C|D2Z|C2R|Z2D)|GetErrorName|GetErrorString|Check|EnsureInitialization|EnsureDestruction)|acquireCUFFTPlan'}
    message: 'cuFFT call is not emulated by gc2cl::fft'
    hint: plan with cufftPlanMany / cufftPlan1d (see cufft.h in helper_runtime/include)
    code: GC2CL-W213
    examples:
      - input: "cufftSetStream(plan, stream);"
        expect: "cufftSetStream(plan, stream);"
      - input: "cufftMakePlanMany(plan, 1, n, NULL, 1, 8, NULL, 1, 8, CUFFT_Z2Z, 1, &ws);"
        expect: "cufftMakePlanMany(plan, 1, n, NULL, 1, 8, NULL, 1, 8, CUFFT_Z2Z, 1, &ws);"
    untouched:
      - "cufftExecZ2Z(*cufftEnsureInitialization(8, 1, 1, 8, CUFFT_Z2Z), (cufftDoubleComplex *)&(*gpu_x)[0], (cufftDoubleComplex *)&(*gpu_y)[0], CUFFT_FORWARD);"
      - "fftPlanHandle = acquireCUFFTPlan(1, &N, &N, 1, 1, CUFFT_C2C, 1);"
      - "cufftPlanMany(&plan, 1, &n, &n, 1, 8, &n, 1, 8, CUFFT_D2Z, 4);"
      - "// cufftSetStream(plan, s)"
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
