# Overhead benchmark (not a test): the helper's launch + copy path against the same raw OpenCL
# calls, interleaved, medians side by side. Run: build-rt/helper_runtime/bench/gc2cl_runtime_overhead_bench
add_executable(gc2cl_runtime_overhead_bench overhead_bench.cc)
target_compile_definitions(gc2cl_runtime_overhead_bench PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_BENCH_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           GC2CL_DEVICE_DIR="${GC2CL_DEVICE_INCLUDE_DIR}")
target_link_libraries(gc2cl_runtime_overhead_bench PRIVATE gc2cl_runtime)
gc2cl_warnings(gc2cl_runtime_overhead_bench)

# Library emulations against CPU references (not a test): docs/performance.md, "Library calls".
#   build/release/helper_runtime/bench/gc2cl_library_bench [repetitions]
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
if(TARGET gc2cl_blas AND TARGET gc2cl_fft AND FFTW3_FOUND)
  add_executable(gc2cl_library_bench library_bench.cc)
  target_link_libraries(gc2cl_library_bench PRIVATE gc2cl::blas gc2cl::fft PkgConfig::FFTW3)
  gc2cl_warnings(gc2cl_library_bench)
endif()

# clFFT against VkFFT (OpenCL backend, header-only libvkfft-dev), where both are installed.
find_path(GC2CL_VKFFT_INCLUDE vkFFT.h)
if(TARGET gc2cl_fft AND GC2CL_VKFFT_INCLUDE)
  add_executable(gc2cl_fft_compare_bench fft_compare_bench.cc)
  target_include_directories(gc2cl_fft_compare_bench PRIVATE ${GC2CL_VKFFT_INCLUDE})
  target_compile_definitions(gc2cl_fft_compare_bench PRIVATE CL_TARGET_OPENCL_VERSION=120)
  target_link_libraries(gc2cl_fft_compare_bench PRIVATE clFFT OpenCL::OpenCL)
endif()

# Thrust-utility scans: the line kernel against Boost.Compute and a host loop (not a test):
# docs/performance.md, "Thrust utilities".   build/release/helper_runtime/bench/gc2cl_scan_bench
add_executable(gc2cl_scan_bench scan_bench.cc)
target_link_libraries(gc2cl_scan_bench PRIVATE gc2cl::thrust)
gc2cl_warnings(gc2cl_scan_bench)
