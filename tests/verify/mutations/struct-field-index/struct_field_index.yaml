# A deliberately wrong rule (verify's mutation test): a struct's array field is written one
# element off (device_symbols' stats_T.peak[4]), so verify must reach into struct fields.
rules:
  - id: mutation/struct-field-index
    phase: math
    scope: device
    status: supported
    description: 'WRONG on purpose: peak[i] = ... -> peak[(i + 1) % 4] = ...'
    pattern: '\bpeak\[i\]\s*='
    replace: 'peak[(i + 1) % 4] ='
    examples:
      - input: "      stats->peak[i] = ((real32_T)(x[i] * 2.0));"
        expect: "      stats->peak[(i + 1) % 4] = ((real32_T)(x[i] * 2.0));"
