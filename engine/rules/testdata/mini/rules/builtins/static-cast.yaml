rules:
  - id: cxx/static-cast
    phase: cxx-lowering
    scope: device
    status: supported
    description: static_cast<T>(e) -> ((T)(e)), nested casts included
    pattern: '\bstatic_cast\s*${type:angles}\s*${expr:parens}'
    replace: '((${type})(${expr}))'
    repeat: true
    examples:
      - input: "x = static_cast<int>(static_cast<double>(a) / 2.0);"
        expect: "x = ((int)(((double)(a)) / 2.0));"
      - input: "x = static_cast<unsigned int>(f(a,\n  (b)));"
        expect: "x = ((unsigned int)(f(a,\n  (b))));"
    untouched:
      - '"static_cast<int>(x)"'
