rules:
  - id: atomics/integer
    phase: atomics
    scope: device
    status: supported
    description: atomicAdd -> gc2cl_atomicAdd (one overloaded name in gc2cl_device.h for int, uint, float, and 64-bit/double where the target has int64 atomics); atomicSub/Exch/Min/Max/And/Or/Xor on int/uint -> atomic_sub/... (OpenCL 1.2 core, __global or __local)
    note: atomicSub/Min/Max/And/Or/Xor on 64-bit or floating-point data have no OpenCL 1.2 form; such a call fails the OpenCL build and is reported by --check
    pattern: '\b(?P<f>atomicAdd|atomicSub|atomicExch|atomicMin|atomicMax|atomicAnd|atomicOr|atomicXor)\s*\('
    replace: '${f|cl}('
    maps:
      cl: {atomicAdd: gc2cl_atomicAdd, atomicSub: atomic_sub, atomicExch: atomic_xchg, atomicMin: atomic_min, atomicMax: atomic_max, atomicAnd: atomic_and, atomicOr: atomic_or, atomicXor: atomic_xor}
    examples:
      - input: "atomicAdd(&count[0], 1);"
        expect: "gc2cl_atomicAdd(&count[0], 1);"
      - input: "(void)atomicMax(&best[0], v);"
        expect: "(void)atomic_max(&best[0], v);"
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
  - id: atomics/inc-dec
    phase: report
    scope: device
    status: unsupported
    description: atomicInc / atomicDec (wrap-around semantics) are reported
    pattern: '\b(?P<f>atomicInc|atomicDec)\s*\('
    message: 'atomicInc/atomicDec wrap at a limit; OpenCL atomic_inc does not'
    code: GC2CL-W226
    examples:
      - input: "atomicInc(&c, 10U);"
        expect: "atomicInc(&c, 10U);"
    untouched:
      - "// atomicInc(&c, 10U)"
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
