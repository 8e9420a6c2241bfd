rules:
  - id: atomics/integer
    phase: atomics
    scope: device
    status: supported
    description: atomicAdd/Sub/Exch/Min/Max/And/Or/Xor/Inc/Dec -> gc2cl_atomic* (one overloaded name each in gc2cl_device.h, on __global and __local memory; int/uint in core OpenCL 1.2, float for Add and Exch, long/ulong where the device has cl_khr_int64_base_atomics (Add, Sub, Exch) or cl_khr_int64_extended_atomics (Min, Max, And, Or, Xor), double Add on __global with fp64; Inc/Dec wrap at their limit as CUDA's)
    note: a width the device lacks has no overload; such a call fails the OpenCL build and is reported by verification
    pattern: '\b(?P<f>atomicAdd|atomicSub|atomicExch|atomicMin|atomicMax|atomicAnd|atomicOr|atomicXor|atomicInc|atomicDec)\s*\('
    replace: 'gc2cl_${f}('
    examples:
      - input: "atomicAdd(&count[0], 1);"
        expect: "gc2cl_atomicAdd(&count[0], 1);"
      - input: "(void)atomicMax(&best[0], v);"
        expect: "(void)gc2cl_atomicMax(&best[0], v);"
      - input: "old = atomicInc(&ring[0], 15U);"
        expect: "old = gc2cl_atomicInc(&ring[0], 15U);"
    untouched:
      - "// atomicAdd(&count[0], 1)"
      - "myatomicAdd(x);"
  - id: atomics/cas
    phase: atomics
    scope: device
    status: supported
    description: atomicCAS(p, cmp, val) -> atom_cmpxchg(p, cmp, val) (32-bit core; 64-bit through cl_khr_int64_base_atomics)
    pattern: '\batomicCAS\s*\('
    replace: 'atom_cmpxchg('
    examples:
      - input: "old = atomicCAS(address_as_up, assumed, v);"
        expect: "old = atom_cmpxchg(address_as_up, assumed, v);"
    untouched:
      - "// atomicCAS(p, a, b)"
  - id: atomics/generated-helper-names
    phase: atomics
    scope: device
    status: supported
    description: GPU Coder's generated CAS-loop helpers atomicOp<type> are renamed gc2cl_atomicOp<type> (the atomic* prefix is CUDA's namespace)
    pattern: '\batomicOp(?P<t>\w+)\b'
    replace: 'gc2cl_atomicOp${t}'
    examples:
      - input: "real_T atomicOpreal_T(__global real_T *address, real_T value);"
        expect: "real_T gc2cl_atomicOpreal_T(__global real_T *address, real_T value);"
    untouched:
      - "// atomicOpreal_T(&total[0], x[i]);"
      - "myatomicOpreal_T(x);"
