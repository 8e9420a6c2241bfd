# PoCL's CPU device (pthread driver): full profile, doubles and 64-bit integers, no argument limit
# worth packing for. The default target of the GPU Coder ruleset.
name: pocl-cpu
description: PoCL CPU device (full profile OpenCL 1.2+, fp64 and int64 available)
packing: never
max_kernel_args: 0
max_parameter_size: 1024
max_work_group_size: 4096
fp64: true
int64: true
# a * b + c rounds twice, as in the export's C++ and MATLAB (no FMA contraction): results
# reproducible across devices and against `gc2cl verify`'s CPU reference. true: as nvcc --fmad=true.
fp_contract: false
embedded_profile: false
opencl_c_version: "1.2"
build_options: ["-cl-std=CL1.2"]
build_system: cmake
