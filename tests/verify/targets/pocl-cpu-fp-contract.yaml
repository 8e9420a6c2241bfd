# PoCL CPU with FMA contraction allowed: what the default (fp_contract: false) guards against, for
# the verify test that shows the 4-ulp bound catches it.
name: pocl-cpu-fp-contract
description: PoCL CPU device, a * b + c contracted into FMAs (as nvcc --fmad=true)
packing: never
max_kernel_args: 0
max_parameter_size: 1024
max_work_group_size: 4096
fp64: true
int64: true
fp_contract: true
embedded_profile: false
opencl_c_version: "1.2"
build_options: ["-cl-std=CL1.2"]
build_system: cmake
