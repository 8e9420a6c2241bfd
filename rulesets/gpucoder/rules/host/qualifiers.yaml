rules:
  - id: qualifiers/host-device
    phase: qualifiers
    scope: host
    status: supported
    description: __host__ / __device__ on functions kept on the host (__host__ __device__) are dropped
    note: the split copies __host__ __device__ functions into the .cl as well
    pattern: '\b(?P<q>__host__|__device__)\s+'
    replace: ''
    examples:
      - input: "static __host__ __device__ real_T sq(real_T x);"
        expect: "static real_T sq(real_T x);"
    untouched:
      - "// __host__ __device__ in a comment"
      - "int my__host__x;"
      - "const char* q = \"__device__ \";"
  - id: qualifiers/restrict-host
    phase: qualifiers
    scope: host
    status: supported
    description: __restrict__ -> __restrict (GCC/Clang spelling)
    pattern: '\b__restrict__\b'
    replace: '__restrict'
    examples:
      - input: "void f(real_T *__restrict__ p);"
        expect: "void f(real_T *__restrict p);"
    untouched:
      - "// __restrict__"
      - "int x__restrict__y;"
