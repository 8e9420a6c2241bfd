rules:
  - id: qualifiers/shared
    phase: qualifiers
    scope: device
    status: supported
    description: __shared__ T x[N]; -> __local T x[N]; (the split hoists nested ones to kernel scope)
    note: __shared__ inside a __device__ helper is reported by the split (OpenCL allows __local only at kernel scope)
    pattern: '\b__shared__\b'
    replace: '__local'
    examples:
      - input: "  __shared__ real_T tile[324];"
        expect: "  __local real_T tile[324];"
    untouched:
      - "// __shared__ real_T tile[324];"
      - "int my__shared__;"
  - id: qualifiers/restrict
    phase: qualifiers
    scope: device
    status: supported
    description: __restrict__ -> restrict
    pattern: '\b__restrict__\b'
    replace: 'restrict'
    examples:
      - input: "__global real_T *__restrict__ p"
        expect: "__global real_T *restrict p"
    untouched:
      - "/* __restrict__ */"
  - id: qualifiers/ldg
    phase: qualifiers
    scope: device
    status: supported
    description: __ldg(p) (read-only cache load) -> (*(p))
    pattern: '\b__ldg\s*${p:parens}'
    replace: '(*(${p}))'
    examples:
      - input: "v = __ldg(&x[i + 1]);"
        expect: "v = (*(&x[i + 1]));"
    untouched:
      - "// __ldg(&x[i])"
      - "my__ldg(x);"
