rules:
  - id: host/cuda-memcpy
    phase: host-api
    scope: host
    status: supported
    description: cudaMemcpy(dst, src, n, kind) -> gc2cl::memcpy(dst, src, n, kind)
    pattern: '\bcudaMemcpy\s*\(${dst:arg},${src:arg},${bytes:arg},${kind:arg}\)'
    replace: 'gc2cl::memcpy(${dst}, ${src}, ${bytes}, ${kind|kind})'
    maps:
      kind:
        cudaMemcpyHostToDevice: gc2cl::H2D
        cudaMemcpyDeviceToHost: gc2cl::D2H
    examples:
      - input: "cudaMemcpy(*gpu_x, (void *)&x[0],\n           8000ULL, cudaMemcpyHostToDevice);"
        expect: "gc2cl::memcpy(*gpu_x, (void *)&x[0], 8000ULL, gc2cl::H2D);"
    untouched:
      - 'mycudaMemcpy(a, b, c, d);'
  - id: report/cublas
    phase: report
    scope: host
    status: unsupported
    description: cuBLAS calls are not translated
    pattern: '\bcublas[A-Z]\w*\s*\('
    message: cuBLAS call is not translated
    hint: keep this function on the CPU or link an OpenCL BLAS
    code: GC2CL-W210
    severity: warning
    examples:
      - input: 'cublasSgemm(h, a);'
        expect: 'cublasSgemm(h, a);'
    untouched:
      - '// cublasSgemm(h, a);'
