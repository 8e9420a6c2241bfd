rules:
  - id: includes/cuda-runtime
    phase: includes
    scope: host
    status: supported
    description: cuda_runtime.h / cuda.h / cuda_runtime_api.h -> opencl_helper.h (the emulation)
    sees: [preprocessor]
    pattern: '#[ \t]*include[ \t]*[<"](?P<h>cuda_runtime\.h|cuda_runtime_api\.h|cuda\.h)[>"]'
    replace: '#include "opencl_helper.h"'
    examples:
      - input: "#include \"cuda_runtime.h\"\nint x;\n"
        expect: "#include \"opencl_helper.h\"\nint x;\n"
      - input: "#include <cuda_runtime.h>\n#include <cuda.h>\n"
        expect: "#include \"opencl_helper.h\"\n#include \"opencl_helper.h\"\n"
    untouched:
      - "// #include <cuda_runtime.h>\n"
      - "#include \"my_cuda_runtime.h\"\n"
      - "const char* s = \"#include <cuda.h>\";\n"
  - id: includes/cuda-library-mapped
    phase: includes
    scope: host
    status: supported
    description: cublas_v2.h / cublas_api.h / cusolverDn.h / cusolver_common.h / cufft.h / cuComplex.h -> helper_runtime's headers of the same name (CLBlast, LAPACKE, clFFT)
    note: the out-dir links gc2cl::blas / gc2cl::solver / gc2cl::fft when its code calls them
    sees: [preprocessor]
    pattern: '#[ \t]*include[ \t]*[<"](?P<h>cublas_v2\.h|cublas_api\.h|cusolverDn\.h|cusolver_common\.h|cufft\.h|cuComplex\.h)[>"]'
    replace: '#include "${h}"'
    examples:
      - input: "#include \"cublas_v2.h\"\n"
        expect: "#include \"cublas_v2.h\"\n"
      - input: "#include <cusolverDn.h>\n#include <cuComplex.h>\n#include <cufft.h>\n"
        expect: "#include \"cusolverDn.h\"\n#include \"cuComplex.h\"\n#include \"cufft.h\"\n"
    untouched:
      - "// #include <cublas_v2.h>\n"
      - "#include \"mycublas_v2.h\"\n"
      - "const char* s = \"#include <cusolverDn.h>\";\n"
  - id: includes/cuda-library-headers
    phase: includes
    scope: host
    status: unsupported
    description: legacy cuBLAS (cublas.h) and cuRAND headers are reported (no OpenCL counterpart; cuda_fp16.h is helper_runtime's)
    sees: [preprocessor]
    pattern: '#[ \t]*include[ \t]*[<"](?P<h>cublas\.h|curand\.h)[>"]'
    message: 'CUDA library header included: its calls are not translated'
    hint: move this part to the host (a CPU BLAS/LAPACK/FFT) or to a hand-written OpenCL kernel
    severity: warning
    code: GC2CL-W210
    examples:
      - input: "#include \"curand.h\"\n"
        expect: "#include \"curand.h\"\n"
    untouched:
      - "// #include \"curand.h\"\n"
      - "#include \"cufft.h\"\n"
      - "#include \"mycublas.h\"\n"
      - "#include \"cublas_v2.h\"\n"
      - "#include \"cuda_fp16.h\"\n"
