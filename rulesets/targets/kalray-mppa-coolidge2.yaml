# Kalray MPPA Coolidge2 through its PoCL-based OpenCL runtime (the study's board). Scalars are
# always packed into one struct buffer, as the study does. Kalray does not publish its parameter
# limit: 256 bytes is the OpenCL embedded-profile guarantee; copy this file and raise it (or use
# --target FILE) when the real limit is known. Doubles and 64-bit integers need cl_khr_fp64 /
# cles_khr_int64 on the embedded profile, so their use is flagged.
name: kalray-mppa-coolidge2
description: Kalray MPPA Coolidge2 (PoCL-based OpenCL 1.2 embedded profile, kvx-poclcc kernels)
packing: always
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
build_system: kalray-make
