rules:
  - id: cxx/static-cast
    phase: cxx
    scope: all
    status: supported
    description: static_cast<T>(e) -> ((T)(e)), nested ones by repeat
    pattern: '\bstatic_cast\s*<${t:type}>\s*${e:parens}'
    replace: '((${t})(${e}))'
    repeat: true
  - id: cxx/vector
    phase: cxx
    scope: host
    status: partial
    description: std::vector<T> -> vec<T>
    pattern: '\bstd::vector\s*${t:angles}'
    replace: 'vec<${t}>'
  - id: cxx/unroll
    phase: cxx
    scope: all
    status: partial
    description: strip a braces wrapper
    pattern: '\bUNROLL\s*${b:braces}'
    replace: '${b}'
  - id: cxx/index
    phase: cxx
    scope: device
    status: partial
    description: brackets and numbers
    pattern: '\b${arr}${i:brackets}\s*=\s*${n:number}'
    replace: '${arr}[${i}] = (${n})'
  - id: cxx/comment-word
    phase: cxx
    scope: all
    status: partial
    description: a rule that sees comments and strings
    pattern: '\bCUDA\b'
    replace: 'OpenCL'
    sees: [code, comments, strings, preprocessor]
