rules:
  - id: includes/cuda-runtime
    phase: includes
    scope: host
    status: supported
    description: the CUDA runtime header becomes the helper runtime's
    sees: [preprocessor]
    pattern: '#\s*include\s*[<"]cuda_runtime\.h[>"]'
    replace: '#include "opencl_helper.h"'
    examples:
      - input: "#include \"cuda_runtime.h\"\nint x;\n"
        expect: "#include \"opencl_helper.h\"\nint x;\n"
      - input: "#include <cuda_runtime.h>\n"
        expect: "#include \"opencl_helper.h\"\n"
    untouched:
      - "// #include <cuda_runtime.h>\n"
