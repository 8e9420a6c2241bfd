# A deliberately wrong rule (verify's mutation test): the block barrier is dropped.
rules:
  - id: mutation/dropped-barrier
    phase: qualifiers
    scope: device
    status: supported
    description: 'WRONG on purpose: __syncthreads(); -> ;'
    pattern: '\b__syncthreads\s*\(\s*\)\s*;'
    replace: ';'
    examples:
      - input: "  __syncthreads();"
        expect: "  ;"
