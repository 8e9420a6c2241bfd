rules:
  - id: test/undefined-hole
    phase: builtins
    scope: device
    status: supported
    description: replace names ${nope}, the pattern defines only ${name}
    pattern: '\bfoo\(${name}\)'
    replace: 'bar(${nope})'
