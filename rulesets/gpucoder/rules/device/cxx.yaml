rules:
  - id: cxx/static-cast
    phase: casts
    scope: device
    status: supported
    description: static_cast<T>(e) -> ((T)(e)), nested casts included
    pattern: '\bstatic_cast\s*${t:angles}\s*${e:parens}'
    replace: '((${t})(${e}))'
    repeat: true
    where:
      t: {not_matches: '\s*boolean_T\s*'}
    examples:
      - input: "o = static_cast<int32_T>(mwGetGlobalThreadIndex());"
        expect: "o = ((int32_T)(mwGetGlobalThreadIndex()));"
      - input: "x = static_cast<real_T>(static_cast<int32_T>(i) + 1) / 2.0;"
        expect: "x = ((real_T)(((int32_T)(i)) + 1)) / 2.0;"
      - input: "for (; i <= static_cast<uint64_T>(n\n   - 1); i++)"
        expect: "for (; i <= ((uint64_T)(n\n   - 1)); i++)"
    untouched:
      - "// static_cast<int>(x)"
      - "my_static_cast<int>(x);"
      - "printf(\"static_cast<int>(x)\");"
  - id: cxx/static-cast-boolean
    phase: casts
    scope: device
    status: supported
    description: static_cast<boolean_T>(e) -> ((boolean_T)((e) != 0)), C++'s conversion to bool
    note: boolean_T is uchar in OpenCL C (bool cannot cross the kernel boundary), and a plain cast truncates (0.75 -> 0, 2 -> 2)
    pattern: '\bstatic_cast\s*${t:angles}\s*${e:parens}'
    replace: '((boolean_T)((${e}) != 0))'
    repeat: true
    where:
      t: {matches: '\s*boolean_T\s*'}
    examples:
      - input: "b[i] = static_cast<boolean_T>(u[i]);"
        expect: "b[i] = ((boolean_T)((u[i]) != 0));"
      - input: "f = static_cast<boolean_T>(static_cast<boolean_T>(x) && (y > 0.5));"
        expect: "f = ((boolean_T)((((boolean_T)((x) != 0)) && (y > 0.5)) != 0));"
    untouched:
      - "b = static_cast<int32_T>(x);"
  - id: cxx/reinterpret-cast
    phase: cxx-lowering
    scope: device
    status: partial
    description: reinterpret_cast<T>(e) -> ((T)(e)); pointer casts then get their address space from address-spaces rules
    pattern: '\breinterpret_cast\s*${t:angles}\s*${e:parens}'
    replace: '((${t})(${e}))'
    repeat: true
    examples:
      - input: "u = reinterpret_cast<uint32_T *>(p);"
        expect: "u = ((uint32_T *)(p));"
    untouched:
      - "// reinterpret_cast<int *>(p)"
  - id: cxx/brace-init-for
    phase: cxx-lowering
    scope: device
    status: supported
    description: 'for (T i{v}; ...) -> for (T i = v; ...)'
    pattern: '\bfor\s*\(\s*${t:type}\s+${i}\s*${v:braces}\s*;'
    replace: 'for (${t} ${i} = ${v};'
    examples:
      - input: "for (uint64_T loopIdx{gThreadId}; loopIdx <= n; loopIdx += gStride) {"
        expect: "for (uint64_T loopIdx = gThreadId; loopIdx <= n; loopIdx += gStride) {"
      - input: "for (int32_T n{0}; n < N; n++) {"
        expect: "for (int32_T n = 0; n < N; n++) {"
    untouched:
      - "// for (int32_T n{0}; n < N; n++)"
      - "for (n = 0; n < N; n++) {"
  - id: cxx/brace-init-declaration
    phase: types
    scope: device
    status: supported
    description: 'T x{v}; -> T x = v; for rtwtypes and built-in scalar types'
    pattern: '\b${t:type}\s+${x}\s*${v:braces}\s*;'
    replace: '${t} ${x} = ${v};'
    where:
      t: {matches: '(const\s+)?(u?int(8|16|32|64)_T|real(32|64)?_T|boolean_T|char_T|int|unsigned int|unsigned|float|double|bool|char|long|unsigned long|size_t)'}
      v: {matches: '[^{}]+'}
    examples:
      - input: "  real_T acc{0.0};"
        expect: "  real_T acc = 0.0;"
    untouched:
      - "// real_T acc{0.0};"
      - "creal_T z{0.0, 1.0};"
  - id: cxx/brace-init-array
    phase: types
    scope: device
    status: supported
    description: 'T x[N]{a, b, ...}; -> T x[N] = {a, b, ...}; (OpenCL C has no list-initialisation)'
    pattern: '\b${t:type}\s+${x}\s*${n:brackets}\s*${v:braces}\s*;'
    replace: '${t} ${x}[${n}] = {${v}};'
    examples:
      - input: "  real_T tmp[3]{0.0, 1.0, 2.0};"
        expect: "  real_T tmp[3] = {0.0, 1.0, 2.0};"
      - input: "int32_T idx[2]{};"
        expect: "int32_T idx[2] = {};"
    untouched:
      - "real_T tmp[3] = {0.0, 1.0, 2.0};"
      - "// real_T tmp[3]{0.0};"
  - id: cxx/nullptr
    phase: cxx-lowering
    scope: device
    status: supported
    description: nullptr -> 0 (OpenCL C has no nullptr)
    pattern: '\bnullptr\b'
    replace: '0'
    examples:
      - input: "if (p == nullptr) {"
        expect: "if (p == 0) {"
    untouched:
      - "// nullptr"
      - "int nullptr_count;"
  - id: cxx/namespace-qualifiers
    phase: cxx-lowering
    scope: device
    status: partial
    description: 'ns::f in device code (coder::gpucoder::internal::minFunc_device, R2021+) -> f, the plain name the helper is emitted under'
    note: 'helpers inside namespace blocks are emitted under their plain names; two same-named helpers from different namespaces would collide, which the OpenCL build reports (std:: stays reported by cxx/std-qualified)'
    pattern: '\b(?P<ns>(?:[A-Za-z_]\w*\s*::\s*)+)(?P<name>[A-Za-z_]\w*)'
    replace: '${name}'
    where:
      ns: {not_matches: '\s*std\s*::.*'}
    examples:
      - input: "output = atomicCAS(address, output, coder::gpucoder::internal::\n                       minFunc_device(value, output));"
        expect: "output = atomicCAS(address, output, minFunc_device(value, output));"
      - input: "y[i] = coder::internal::twice(x[i]) + coder::b_sum(x[i]);"
        expect: "y[i] = twice(x[i]) + b_sum(x[i]);"
    untouched:
      - "y = std::abs(x);"
      - "// coder::internal::twice(x)"
      - "x = a ? b : c;"
  - id: cxx/std-qualified
    phase: report
    scope: device
    status: unsupported
    description: 'std:: names in device code are reported'
    pattern: '\bstd\s*::\s*${name}'
    message: 'C++ standard library name in device code'
    hint: OpenCL C has no std::; use the C math builtin of the same name
    code: GC2CL-W224
    examples:
      - input: "y = std::abs(x);"
        expect: "y = std::abs(x);"
    untouched:
      - "// std::abs(x)"
  - id: cxx/reference-declaration
    phase: report
    scope: device
    status: unsupported
    description: C++ references in device code (T &x) are reported
    pattern: '(?m)^[ \t]*${t:type}\s*&\s*${x}\s*[=;,)]'
    where:
      t: {not_matches: '(return|else|case|goto|sizeof)\b.*'}
    message: 'C++ reference in device code'
    hint: OpenCL C has no references
    code: GC2CL-W225
    examples:
      - input: "  real_T &acc = y[0];"
        expect: "  real_T &acc = y[0];"
    untouched:
      - "  a = b & c;"
      - "// real_T &acc = y[0];"
  - id: cxx/opencl-reserved-names
    phase: includes
    scope: device
    status: supported
    description: identifiers that are OpenCL C keywords (kernel, local, constant, half, ...) -> NAME_
    note: GPU Coder keeps MATLAB's variable names, and a convolution's `kernel` or a `half` width is valid C++ but not OpenCL C. In the first phase, so that no later rule sees the old name.
    pattern: '\b(?P<w>kernel|global|local|constant|private|half|complex|imaginary|read_only|write_only|read_write|sampler_t|event_t|image1d_t|image2d_t|image3d_t)\b'
    replace: '${w}_'
    examples:
      - input: "void conv(const real32_T kernel[9], const int32_T half, real32_T local[4096])"
        expect: "void conv(const real32_T kernel_[9], const int32_T half_, real32_T local_[4096])"
      - input: "acc += img[j] * kernel[k];"
        expect: "acc += img[j] * kernel_[k];"
    untouched:
      - "__kernel void k(__global real_T *y, __local real_T *s, __constant real_T *c)"
      - "i = get_local_id(0); j = get_global_id(0);"
      - "// the kernel in local memory"
      - "real_T kernel_size;"
