rules:
  - id: a/holes
    phase: builtins
    scope: device
    status: supported
    description: hostile holes
    pattern: '${args:args}${x:nokind}${:ident}${a}${a}${b:parens'
    replace: '${a|nomap}$ ${${}}$'
    where: {zz: {matches: '(', not_matches: '[['}}
    examples: [{input: 1}, 3, {expect: x}]
    untouched: {a: b}
    maps: {m: [1, 2], n: {a: [b]}}
    sees: code
    repeat: maybe
  - [not, a, map]
  - id: ""
  - id: UPPER/Case
    phase: [list]
