# Overhead benchmark (not a test): the helper's launch + copy path against the same raw OpenCL
# calls, interleaved, medians side by side. Run: build-rt/helper_runtime/bench/gc2cl_runtime_overhead_bench
add_executable(gc2cl_runtime_overhead_bench overhead_bench.cc)
target_compile_definitions(gc2cl_runtime_overhead_bench PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_BENCH_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           GC2CL_DEVICE_DIR="${GC2CL_DEVICE_INCLUDE_DIR}")
target_link_libraries(gc2cl_runtime_overhead_bench PRIVATE gc2cl_runtime)
gc2cl_warnings(gc2cl_runtime_overhead_bench)
