rules:
  - id: warp/shuffle
    phase: report
    scope: device
    status: unsupported
    description: warp shuffles (__shfl_down_sync and the other __shfl*) outside GPU Coder's reduction helpers are reported
    note: GPU Coder uses them only in its shflDown/threadGroupReduction helpers, which the generator rewrites (generator/warp-reduction); what is left here is hand-written or an unknown template
    pattern: '\b(?P<f>__shfl\w*)\s*\('
    message: 'warp shuffle has no OpenCL C 1.2 equivalent'
    hint: the enclosing kernel is reported as not translated; a work-group reduction in __local memory is the OpenCL form
    code: GC2CL-W221
    examples:
      - input: "val += __shfl_down_sync(mask, val, offset);"
        expect: "val += __shfl_down_sync(mask, val, offset);"
    untouched:
      - "// __shfl_down_sync(mask, v, 1)"
      - "my__shfl(x);"
  - id: warp/ballot
    phase: report
    scope: device
    status: unsupported
    description: __activemask / __any_sync / __all_sync, and __ballot_sync outside kernels, are reported
    note: __ballot_sync in a kernel becomes gc2cl_ballot (generator/warp-reduction)
    pattern: '\b(?P<f>__ballot_sync|__activemask|__any_sync|__all_sync|__ballot)\s*\('
    message: 'warp vote has no OpenCL C 1.2 equivalent'
    hint: the enclosing kernel is reported as not translated
    code: GC2CL-W222
    examples:
      - input: "mask = __ballot_sync(MAX_uint32_T, idx < n);"
        expect: "mask = __ballot_sync(MAX_uint32_T, idx < n);"
    untouched:
      - "/* __ballot_sync(m, c) */"
  - id: warp/popc
    phase: math
    scope: device
    status: supported
    description: __popc(x) / __popcll(x) -> popcount(x)
    pattern: '\b(?P<f>__popc|__popcll)\s*\('
    replace: 'popcount('
    examples:
      - input: "n = __popc(mask);"
        expect: "n = popcount(mask);"
    untouched:
      - "// __popc(mask)"
      - "int my__popc;"
