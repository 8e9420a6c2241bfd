rules:
  - id: math/float-suffix
    phase: math
    scope: device
    status: supported
    description: C float variants (floorf, fabsf, sqrtf, expf, hypotf, atan2f, ...) -> the overloaded OpenCL builtin
    note: double versions (floor, fabs, sqrt, exp, hypot, atan2, fmod, pow, fmin, fmax, isnan, isinf, round, ceil, sin, cos, log) are OpenCL builtins already
    pattern: '\b(?P<f>floorf|fabsf|sqrtf|expf|hypotf|atan2f|atanf|roundf|ceilf|sinf|cosf|tanf|fmodf|powf|fminf|fmaxf|logf|log10f|log2f|exp2f|truncf|asinf|acosf|sinhf|coshf|tanhf|cbrtf|rsqrtf)\s*\('
    replace: '${f|base}('
    maps:
      base: {floorf: floor, fabsf: fabs, sqrtf: sqrt, expf: exp, hypotf: hypot, atan2f: atan2, atanf: atan, roundf: round, ceilf: ceil, sinf: sin, cosf: cos, tanf: tan, fmodf: fmod, powf: pow, fminf: fmin, fmaxf: fmax, logf: log, log10f: log10, log2f: log2, exp2f: exp2, truncf: trunc, asinf: asin, acosf: acos, sinhf: sinh, coshf: cosh, tanhf: tanh, cbrtf: cbrt, rsqrtf: rsqrt}
    examples:
      - input: "y = floorf(x) + fabsf (z);"
        expect: "y = floor(x) + fabs(z);"
    untouched:
      - "// floorf(x)"
      - "y = myfloorf(x);"
      - "y = floor(x);"
  - id: math/cudart-constants
    phase: math
    scope: device
    status: supported
    description: CUDART_NAN / CUDART_INF (and _F, CUDART_PI) -> OpenCL NAN / INFINITY / M_PI
    pattern: '\bCUDART_(?P<c>NAN_F|INF_F|NAN|INF|PI_F|PI)\b'
    replace: '${c|value}'
    maps:
      value: {NAN_F: "NAN", INF_F: "INFINITY", NAN: "((double)NAN)", INF: "((double)INFINITY)", PI_F: "M_PI_F", PI: "M_PI"}
    examples:
      - input: "y = CUDART_NAN; z = -CUDART_INF_F;"
        expect: "y = ((double)NAN); z = -INFINITY;"
    untouched:
      - "// CUDART_NAN"
      - "int CUDART_NANx;"
  - id: math/bit-casts
    phase: math
    scope: device
    status: supported
    description: __double_as_longlong / __longlong_as_double / __float_as_uint / __uint_as_float / __float_as_int / __int_as_float -> as_long / as_double / as_uint / as_float / as_int / as_float
    pattern: '\b(?P<f>__double_as_longlong|__longlong_as_double|__float_as_uint|__uint_as_float|__float_as_int|__int_as_float)\s*\('
    replace: '${f|cast}('
    maps:
      cast: {__double_as_longlong: as_long, __longlong_as_double: as_double, __float_as_uint: as_uint, __uint_as_float: as_float, __float_as_int: as_int, __int_as_float: as_float}
    examples:
      - input: "old = atom_cmpxchg(p, assumed, __double_as_longlong(val + __longlong_as_double(assumed)));"
        expect: "old = atom_cmpxchg(p, assumed, as_long(val + as_double(assumed)));"
    untouched:
      - "// __float_as_uint(x)"
      - "my__float_as_uint(x);"
