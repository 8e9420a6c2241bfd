rules:
  - id: host-api/free
    phase: host-api
    scope: host
    status: supported
    description: cudaFree(p)
    pattern: '\bcudaFree\s*${args:parens}'
    replace: 'gc2cl_free(${args})'
  - id: host-api/memcpy
    phase: host-api
    scope: host
    status: supported
    description: cudaMemcpy, four arguments, any line breaks
    pattern: '\bcudaMemcpy\s*\(${dst:arg},${src:arg},${bytes:arg},${kind:arg}\)'
    replace: 'gc2cl_memcpy(${dst}, ${src}, ${bytes}, ${kind|kinds})'
    maps:
      kinds: {cudaMemcpyHostToDevice: H2D, cudaMemcpyDeviceToHost: D2H}
  - id: host-api/include
    phase: host-api
    scope: host
    status: supported
    description: include rewrite, sees preprocessor lines
    pattern: '#\s*include\s*"cuda_runtime\.h"'
    replace: '#include "opencl_helper.h"'
    sees: [code, preprocessor]
  - id: host-api/all-args
    phase: host-api
    scope: host
    status: partial
    description: args hole
    pattern: '\bmwLaunch\s*\(${a:args}\)'
    replace: 'launch(${a})'
  - id: report/host-function
    phase: report
    scope: host
    status: partial
    description: report-only rule restricted to host functions
    pattern: '\bprintf\b'
    message: printf in host code
    inside: host_function
    severity: note
