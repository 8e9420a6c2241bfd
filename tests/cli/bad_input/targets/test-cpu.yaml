# A copy of rulesets/targets/pocl-cpu.yaml under its own name, so bad-input cases do not change
# when the shipped profile does.
name: test-cpu
description: PoCL CPU device (full profile OpenCL 1.2+, fp64 and int64 available)
packing: never
max_kernel_args: 0
max_parameter_size: 1024
max_work_group_size: 4096
fp64: true
int64: true
embedded_profile: false
opencl_c_version: "1.2"
build_options: ["-cl-std=CL1.2"]
build_system: cmake
