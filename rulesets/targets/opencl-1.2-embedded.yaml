# A generic OpenCL 1.2 embedded-profile device: only the guaranteed minimums (256 bytes of kernel
# parameters, no fp64, no 64-bit integers without cles_khr_int64). Scalars are packed only when a
# kernel would exceed the limits.
name: opencl-1.2-embedded
description: Generic OpenCL 1.2 embedded profile (guaranteed minimum limits)
packing: over_limit
max_kernel_args: 0
max_parameter_size: 256
max_work_group_size: 0
fp64: false
int64: false
# a * b + c rounds twice, as in the export's C++ and MATLAB (no FMA contraction): results
# reproducible across devices and against `gc2cl verify`'s CPU reference. true: as nvcc --fmad=true.
fp_contract: false
embedded_profile: true
opencl_c_version: "1.2"
build_options: ["-cl-std=CL1.2"]
build_system: cmake
