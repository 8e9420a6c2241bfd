# Half precision in kernels. The split (engine/translate/half_storage) turns half buffers into
# vload_half / rounding stores and __half locals into floats rounded at each assignment; these
# rules map cuda_fp16.h's intrinsics onto the same representation (a half value held as a float)
# and report what is left.
rules:
  - id: half/conversions
    phase: builtins
    scope: device
    status: supported
    description: __float2half / __float2half_rn / __double2half / __int2half_rn -> gc2cl_to_half (round to nearest even, one rounding from the source type); __half2float -> gc2cl_half_to_float
    pattern: '\b(?P<f>__float2half_rn|__float2half|__double2half|__int2half_rn|__half2float)\s*\('
    replace: '${f|name}('
    maps:
      name: {__float2half_rn: gc2cl_to_half, __float2half: gc2cl_to_half, __double2half: gc2cl_to_half, __int2half_rn: gc2cl_to_half, __half2float: gc2cl_half_to_float}
    examples:
      - input: "y.data[i] = __float2half(0.0F);"
        expect: "y.data[i] = gc2cl_to_half(0.0F);"
      - input: "f = __half2float(h);"
        expect: "f = gc2cl_half_to_float(h);"
    untouched:
      - "// __float2half(x)"
      - "my__float2half(x);"
  - id: half/arithmetic
    phase: builtins
    scope: device
    status: supported
    description: __hadd / __hsub / __hmul / __hdiv / __hneg / __hfma / __habs / hsqrt, the comparisons __heq ... __hge and __hisnan / __hisinf -> gc2cl_h* (the operation in float, or double for fma, rounded once to half as CUDA's)
    pattern: '\b(?P<f>__hadd|__hsub|__hmul|__hdiv|__hneg|__hfma|__habs|hsqrt|__heq|__hne|__hlt|__hle|__hgt|__hge|__hisnan|__hisinf)\s*\('
    replace: '${f|name}('
    maps:
      name: {__hadd: gc2cl_hadd, __hsub: gc2cl_hsub, __hmul: gc2cl_hmul, __hdiv: gc2cl_hdiv, __hneg: gc2cl_hneg, __hfma: gc2cl_hfma, __habs: gc2cl_habs, hsqrt: gc2cl_hsqrt, __heq: gc2cl_heq, __hne: gc2cl_hne, __hlt: gc2cl_hlt, __hle: gc2cl_hle, __hgt: gc2cl_hgt, __hge: gc2cl_hge, __hisnan: gc2cl_hisnan, __hisinf: gc2cl_hisinf}
    examples:
      - input: "h = __hmul(a, b);"
        expect: "h = gc2cl_hmul(a, b);"
    untouched:
      - "// __hadd(a, b)"
  - id: warp/half
    phase: report
    scope: device
    status: unsupported
    description: half precision left after the split's half-storage rewrite (__half2 vectors, half scalar arguments, __shared__ half tiles, casts it does not know) is reported
    pattern: '\b(?P<t>__half2?|half2|__hadd2|__hmul2|__h2div|__floats2half2_rn|__half22float2)\b'
    message: 'half precision construct not translated'
    hint: half buffers, __half locals, static_cast<__half> and the scalar cuda_fp16.h intrinsics are translated; vectors of two halves are not
    code: GC2CL-W223
    examples:
      - input: "__half2 h = x;"
        expect: "__half2 h = x;"
    untouched:
      - "// __half"
      - "int my__half;"
