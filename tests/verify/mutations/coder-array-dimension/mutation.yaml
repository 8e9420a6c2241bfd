# A deliberately wrong rule (verify's mutation test): a loop over a coder::gpu_array's rows stops
# one short (k < y.size(0) - 1), so the last row of every column is left out of its sum. It runs
# on the lowered sizes (y.size(0) -> y_size0), after the split.
rules:
  - id: mutation/coder-array-dimension
    phase: builtins
    scope: device
    status: supported
    description: 'WRONG on purpose: k < y_size0 -> k < y_size0 - 1'
    pattern: '<\s*y_size0\b'
    replace: '< y_size0 - 1'
    examples:
      - input: "for (k = 0; k < y_size0; k++)"
        expect: "for (k = 0; k < y_size0 - 1; k++)"
