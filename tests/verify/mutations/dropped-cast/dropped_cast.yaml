# A deliberately wrong rule (verify's mutation test): static_cast<int32_T>(e) loses its cast, so
# a truncation to an integer disappears. It runs in the builtins phase, before the real casts.
rules:
  - id: mutation/dropped-cast
    phase: builtins
    scope: device
    status: supported
    description: 'WRONG on purpose: static_cast<int32_T>(e) -> (e)'
    pattern: '\bstatic_cast\s*<\s*int32_T\s*>\s*${e:parens}'
    replace: '(${e})'
    examples:
      - input: "b = static_cast<int32_T>(x[k]);"
        expect: "b = (x[k]);"
