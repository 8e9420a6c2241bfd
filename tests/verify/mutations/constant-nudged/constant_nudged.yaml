# A deliberately wrong rule (verify's mutation test): a constant moves by one part in 10^7, far
# more than double rounding but small beside the values: the accuracy mode must not absorb it.
rules:
  - id: mutation/constant-nudged
    phase: math
    scope: device
    status: supported
    description: 'WRONG on purpose: - 1.0; -> - 1.0000001;'
    pattern: '- 1\.0;'
    replace: '- 1.0000001;'
    examples:
      - input: "    y[k] = x[k] * x[k] - 1.0;"
        expect: "    y[k] = x[k] * x[k] - 1.0000001;"
