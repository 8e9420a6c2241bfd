rules:
  - id: host-api/memcpy-to-symbol
    phase: host-api
    scope: host
    status: supported
    description: cudaMemcpyToSymbol(sym, ...) -> cudaMemcpyToSymbol("sym", ...) (named symbol buffer)
    note: the split passes the symbol to the kernels that read it as an extra __constant argument
    pattern: '\bcudaMemcpyToSymbol\s*\(\s*${sym},'
    replace: 'cudaMemcpyToSymbol("${sym}",'
    examples:
      - input: "cudaMemcpyToSymbol(tbl, &x[0], 800ULL, 0ULL, cudaMemcpyHostToDevice);"
        expect: "cudaMemcpyToSymbol(\"tbl\", &x[0], 800ULL, 0ULL, cudaMemcpyHostToDevice);"
      - input: "checkCudaError(cudaMemcpyToSymbol(\n  c_tbl, &b[0], 80ULL, 0ULL, cudaMemcpyHostToDevice), __FILE__, __LINE__);"
        expect: "checkCudaError(cudaMemcpyToSymbol(\"c_tbl\", &b[0], 80ULL, 0ULL, cudaMemcpyHostToDevice), __FILE__, __LINE__);"
    untouched:
      - "// cudaMemcpyToSymbol(tbl, x, 8)"
      - "cudaMemcpyToSymbol(\"tbl\", x, 8);"
      - "mycudaMemcpyToSymbol(tbl, x, 8);"
  - id: host-api/memcpy-from-symbol
    phase: host-api
    scope: host
    status: supported
    description: cudaMemcpyFromSymbol(dst, sym, ...) -> cudaMemcpyFromSymbol(dst, "sym", ...)
    pattern: '\bcudaMemcpyFromSymbol\s*\(${dst:arg},\s*${sym},'
    replace: 'cudaMemcpyFromSymbol(${dst}, "${sym}",'
    examples:
      - input: "cudaMemcpyFromSymbol(&x[0], tbl, 800ULL, 0ULL, cudaMemcpyDeviceToHost);"
        expect: "cudaMemcpyFromSymbol(&x[0], \"tbl\", 800ULL, 0ULL, cudaMemcpyDeviceToHost);"
    untouched:
      - "/* cudaMemcpyFromSymbol(&x[0], tbl, 8) */"
      - "cudaMemcpyFromSymbol(&x[0], \"tbl\", 8);"
