rules:
  - id: launches/chevron
    phase: launches
    scope: all
    status: supported
    description: 'k<<<grid, block>>>(args); -> gc2cl_ref::launch("k", [](auto... a) { k(a...); }, grid, block)(args);'
    note: gc2cl_ref::launch (reference_launch.h) evaluates the arguments once, at the launch, and runs the grid block by block, calling the kernel through the lambda so overloaded kernels resolve as in CUDA; the name says whether the kernel was marked cooperative. A shared-memory size and stream in the configuration are accepted and ignored
    pattern: '\b${kernel}\s*<<<\s*(?P<config>[^;]*?)\s*>>>\s*${args:parens}\s*;'
    replace: 'gc2cl_ref::launch("${kernel}", [](auto... a) { ${kernel}(a...); }, ${config})(${args});'
    examples:
      - input: "  k1<<<grid, block>>>(n, *gpu_x);"
        expect: "  gc2cl_ref::launch(\"k1\", [](auto... a) { k1(a...); }, grid, block)(n, *gpu_x);"
      - input: "k2<<<dim3(4U, 1U, 1U), dim3(32U, 1U, 1U)>>>(a,\n    b);"
        expect: "gc2cl_ref::launch(\"k2\", [](auto... a) { k2(a...); }, dim3(4U, 1U, 1U), dim3(32U, 1U, 1U))(a,\n    b);"
    untouched:
      - "// k1<<<grid, block>>>(n);"
      - "x = a << b;"
