rules:
  - id: address-spaces/pointer-cast
    phase: address-spaces
    scope: device
    status: partial
    description: 'pointer casts in device code get __global: (ulong *)address -> (__global ulong *)address'
    note: GPU Coder casts pointers only in its atomicCAS helpers, on kernel buffers (global memory); a cast of a private or __local pointer fails the OpenCL build and is reported by --check
    pattern: '\(\s*${t:type}\s*\*\s*\)'
    replace: '(__global ${t} *)'
    where:
      t: {not_matches: '.*\b(__global|__local|__constant|__private|global|local|constant|private)\b.*'}
    examples:
      - input: "address_as_up = (ulong *)address;"
        expect: "address_as_up = (__global ulong *)address;"
      - input: "w = (volatile uint *)address;"
        expect: "w = (__global volatile uint *)address;"
    untouched:
      - "x = (__global uint *)address;"
      - "y = (a * b);"
      - "// (ulong *)address"
  - id: address-spaces/pointer-local
    phase: address-spaces
    scope: device
    status: partial
    description: 'pointer variables declared in device code get __global: ulong *address_as_up; -> __global ulong *address_as_up;'
    note: the same assumption as pointer-cast (device pointers in GPU Coder output point to kernel buffers)
    pattern: '(?m)^(?P<ind>[ \t]*)${t:type}\s*\*\s*${x}\s*;'
    replace: '${ind}__global ${t} *${x};'
    where:
      t: {not_matches: '.*\b(__global|__local|__constant|__private|global|local|constant|private|return|else|case|goto|sizeof)\b.*'}
    examples:
      - input: "  ulong *address_as_up;\n"
        expect: "  __global ulong *address_as_up;\n"
    untouched:
      - "  __global ulong *p;\n"
      - "  return *p;\n"
      - "  x = a * b;\n"
