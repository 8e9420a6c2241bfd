rules:
  - id: builtins/thread-idx
    phase: builtins
    scope: device
    status: supported
    description: threadIdx.x/y/z -> get_local_id(0/1/2)
    pattern: '\bthreadIdx\.${axis}\b'
    replace: 'get_local_id(${axis|dim})'
    maps:
      dim: {x: "0", y: "1", z: "2"}
    where:
      axis: {matches: '[xyz]', not_matches: 'w'}
    inside: kernel
    sees: [code, comments]
    repeat: true
    examples:
      - input: 'int i = threadIdx.x;'
        expect: 'int i = get_local_id(0);'
    untouched:
      - '// threadIdx.x in a comment'
  - id: host-api/memcpy
    phase: host-api
    scope: host
    status: partial
    description: cudaMemcpy with any line breaks
    pattern: '\bcudaMemcpy\s*\(${dst:arg},${src:arg},${bytes:arg},${kind:arg}\)'
    replace: 'gc2cl::memcpy(${dst}, ${src}, ${bytes}, ${kind})'
    examples:
      - input: "cudaMemcpy(&x[0],\n  *gpu_y, 80ULL, cudaMemcpyDeviceToHost);"
        expect: "gc2cl::memcpy(&x[0], *gpu_y, 80ULL, cudaMemcpyDeviceToHost);"
  - id: report/shfl
    phase: report
    scope: device
    status: unsupported
    description: warp shuffles
    pattern: '\b__shfl\w*\s*${args:parens}${rest:braces}${t:type}${n:number}${b:brackets}${a:angles}'
    message: warp shuffle has no OpenCL 1.2 equivalent
    hint: rewrite as a local-memory reduction
    severity: error
    code: GC2CL-W201
    examples:
      - input: '__shfl_down_sync(m, v, 1){ } const unsigned int * 1.5e-3f [i] <a<b>>'
        expect: '__shfl_down_sync(m, v, 1){ } const unsigned int * 1.5e-3f [i] <a<b>>'
