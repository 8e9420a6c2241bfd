# CUDA -> C++ for the CPU reference of `gc2cl verify`. Each of an export's .cu files becomes one
# .cpp compiled against helper_runtime/reference/cuda_reference.h (-include), which defines the
# qualifiers, builtins, runtime API and device functions. These rules make only the changes a
# header cannot: launch syntax, __shared__ storage, and which kernels need barriers. The kernel
# phase comes last because its rule spans a whole kernel, which earlier edits lie inside.
name: cuda-cpu-reference
description: GPU Coder CUDA -> C++ that runs the kernels on the CPU (verify's reference)
phases: [memory, launches, kernels]
rule_dirs: [rules]
