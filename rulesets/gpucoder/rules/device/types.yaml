rules:
  - id: types/long-long
    phase: types
    scope: device
    status: supported
    description: 'long long [int] -> long, unsigned long long [int] -> ulong (64-bit in OpenCL C)'
    pattern: '\b(?:(?P<u>unsigned)\s+)?long\s+long(?:\s+int)?\b'
    replace: '${u|ll}'
    maps:
      ll: {"": "long", unsigned: "ulong"}
    examples:
      - input: "unsigned long long int old; long long n; unsigned long long m;"
        expect: "ulong old; long n; ulong m;"
    untouched:
      - "// unsigned long long int old;"
      - "long x;"
      - "int long_long;"
  - id: types/signed-char
    phase: types
    scope: device
    status: supported
    description: 'signed char -> char (OpenCL char is signed)'
    pattern: '\bsigned\s+char\b'
    replace: 'char'
    examples:
      - input: "signed char c;"
        expect: "char c;"
    untouched:
      - "unsigned char c;"
      - "// signed char"
