rules:
  - id: test/open-quote
    phase: builtins
    scope: device
    status: supported
    description: "the closing quote is missing
    pattern: '\bfoo\b'
    replace: 'bar'
