# A deliberately wrong rule (verify's mutation test): a kernel's bound is one short, so the last
# element of a double output is never computed. Small damage: verify's default accuracy mode must
# still catch it.
rules:
  - id: mutation/loop-bound
    phase: math
    scope: device
    status: supported
    description: 'WRONG on purpose: k < 64 -> k < 63'
    pattern: '\bk < 64\b'
    replace: 'k < 63'
    examples:
      - input: "  if (k < 64) {"
        expect: "  if (k < 63) {"
