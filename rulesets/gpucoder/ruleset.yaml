# GPU Coder CUDA -> OpenCL C 1.2 (device) + C++17 against helper_runtime (host). The CUDA split
# (engine/translate) has already moved kernels and helpers into the .cl and replaced launches; these
# phases rewrite what is left token by token. Two rules of one phase may not edit overlapping text,
# so nesting constructs sit in different phases: casts before the brace-init `for` headers that may
# hold them, types before address spaces (which look at the final type spellings).
name: gpucoder
description: GPU Coder (R2017b-R2024a) CUDA exports -> OpenCL C 1.2 kernels + C++17 host code
phases: [includes, qualifiers, builtins, casts, cxx-lowering, types, address-spaces, math, atomics, host-api, report]
rule_dirs: [rules]
default_target: pocl-cpu
