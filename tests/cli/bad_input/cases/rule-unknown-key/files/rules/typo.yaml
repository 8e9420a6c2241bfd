rules:
  - id: test/typo
    phase: builtins
    scope: device
    status: supported
    description: misspelt pattern key
    patern: '\bfoo\b'
    replace: 'bar'
