rules:
  - id: launches/chevron
    phase: launches
    scope: all
    status: supported
    description: 'k<<<grid, block>>>(args); -> gc2cl_ref::launch(k, grid, block)(args);'
    note: gc2cl_ref::launch (reference_launch.h) converts the arguments to the kernel's parameter types once and runs the grid block by block; a shared-memory size and stream in the configuration are accepted and ignored
    pattern: '\b${kernel}\s*<<<\s*(?P<config>[^;]*?)\s*>>>\s*${args:parens}\s*;'
    replace: 'gc2cl_ref::launch(${kernel}, ${config})(${args});'
    examples:
      - input: "  k1<<<grid, block>>>(n, *gpu_x);"
        expect: "  gc2cl_ref::launch(k1, grid, block)(n, *gpu_x);"
      - input: "k2<<<dim3(4U, 1U, 1U), dim3(32U, 1U, 1U)>>>(a,\n    b);"
        expect: "gc2cl_ref::launch(k2, dim3(4U, 1U, 1U), dim3(32U, 1U, 1U))(a,\n    b);"
    untouched:
      - "// k1<<<grid, block>>>(n);"
      - "x = a << b;"
