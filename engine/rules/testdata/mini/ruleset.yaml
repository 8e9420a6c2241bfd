# A small fixture ruleset for the engine's own tests (not the GPU Coder ruleset).
name: mini
description: fixture ruleset for engine tests
phases: [includes, builtins, cxx-lowering, host-api, report]
rule_dirs: [rules]
default_target: pocl-cpu
leftovers:
  - id: leftover/cublas
    scope: host
    pattern: '\bcublas[A-Z]\w*'
    message: cuBLAS call left in host code
    code: GC2CL-W310
