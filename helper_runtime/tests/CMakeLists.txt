# helper_runtime tests.
#   gc2cl_runtime_unit_tests  pure C++ (no OpenCL linked): pointer table, address space, memory
#                             API over a fake backend, launch parameters/geometry, config, profile.
#   gc2cl_runtime_cl_tests    the whole runtime on a real OpenCL device (PoCL here); exits 77, which
#                             CTest reports as skipped, when no OpenCL platform exists.
# The top level finds Catch2 only when GC2CL_BUILD_TESTS is already cached: be independent of that.
if(NOT TARGET Catch2::Catch2)
  find_package(Catch2 2.13 REQUIRED)
endif()

add_executable(gc2cl_runtime_unit_tests
  block_structure_scan_test.cc
  cl_errors_test.cc
  device_memory_test.cc
  fp16_host_test.cc
  launch_parameters_test.cc
  pointer_table_test.cc
  profile_stats_test.cc
  runtime_config_test.cc
  worker_pinning_test.cc
)
target_include_directories(gc2cl_runtime_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src
                           $<TARGET_PROPERTY:OpenCL::OpenCL,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(gc2cl_runtime_unit_tests PRIVATE CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(gc2cl_runtime_unit_tests PRIVATE gc2cl_runtime_core Catch2::Catch2)
gc2cl_link_catch_main(gc2cl_runtime_unit_tests)
gc2cl_warnings(gc2cl_runtime_unit_tests)
catch_discover_tests(gc2cl_runtime_unit_tests TEST_PREFIX "runtime.unit.")

# The OpenCL tests' Catch2 main, compiled once for all of them (Catch2's runner is the slowest
# file to compile, over a minute under the sanitizers).
add_library(gc2cl_cl_test_main STATIC cl_test_main.cc)
target_compile_definitions(gc2cl_cl_test_main PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels")
target_link_libraries(gc2cl_cl_test_main PUBLIC gc2cl_runtime Catch2::Catch2)

add_executable(gc2cl_runtime_cl_tests
  cl_runtime_test.cc
  cl_launch_test.cc
  cl_modes_test.cc
  cl_streams_test.cc
  mathworks_host_test.cc
)
target_include_directories(gc2cl_runtime_cl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/kernels)
target_compile_definitions(gc2cl_runtime_cl_tests PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels"
                           GC2CL_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
target_link_libraries(gc2cl_runtime_cl_tests PRIVATE gc2cl_cl_test_main gc2cl_runtime Catch2::Catch2)
gc2cl_warnings(gc2cl_runtime_cl_tests)
catch_discover_tests(gc2cl_runtime_cl_tests TEST_PREFIX "runtime.cl."
                     PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})

# GC2CL_PROFILE=1 prints the summary at exit: run a tiny program and match its stderr.
add_executable(gc2cl_runtime_profile_exit profile_exit_main.cc)
target_compile_definitions(gc2cl_runtime_profile_exit PRIVATE
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels")
target_link_libraries(gc2cl_runtime_profile_exit PRIVATE gc2cl_runtime)
gc2cl_warnings(gc2cl_runtime_profile_exit)
add_test(NAME runtime.cl.profile_summary_at_exit COMMAND gc2cl_runtime_profile_exit)
set_tests_properties(runtime.cl.profile_summary_at_exit PROPERTIES
  ENVIRONMENT "GC2CL_PROFILE=1"
  SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE}
  PASS_REGULAR_EXPRESSION "kernel +scale +3 .*transfer +DtoH +1 .*total: 3 kernels")

# Exit with a launch still queued when the buffers are freed: cudaFree waits for it (PoCL's
# compiler crashed when that launch ran during exit). The summary must list both kernels.
add_executable(gc2cl_runtime_exit_after_free exit_after_free_main.cc)
target_compile_definitions(gc2cl_runtime_exit_after_free PRIVATE
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels"
                           GC2CL_TEST_POCL_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/exit_after_free_pocl_cache")
target_link_libraries(gc2cl_runtime_exit_after_free PRIVATE gc2cl_runtime)
gc2cl_warnings(gc2cl_runtime_exit_after_free)
add_test(NAME runtime.cl.exit_after_free_with_launch_queued COMMAND gc2cl_runtime_exit_after_free)
set_tests_properties(runtime.cl.exit_after_free_with_launch_queued PROPERTIES
  ENVIRONMENT "GC2CL_PROFILE=1"
  SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE}
  PASS_REGULAR_EXPRESSION "kernel +busy +1 .*kernel +scale +1 .*total: 2 kernels")

# The library emulations on a real device (PoCL), each against a CPU reference; skipped (77)
# without an OpenCL platform, like gc2cl_runtime_cl_tests.
if(TARGET gc2cl_blas)
add_executable(gc2cl_blas_cl_tests cl_blas_test.cc)
target_compile_definitions(gc2cl_blas_cl_tests PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels")
target_link_libraries(gc2cl_blas_cl_tests PRIVATE gc2cl_cl_test_main gc2cl::blas Catch2::Catch2)
gc2cl_warnings(gc2cl_blas_cl_tests)
catch_discover_tests(gc2cl_blas_cl_tests TEST_PREFIX "runtime.blas."
                     PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
endif()

if(TARGET gc2cl_solver)
add_executable(gc2cl_solver_cl_tests cl_solver_test.cc)
target_compile_definitions(gc2cl_solver_cl_tests PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels")
target_link_libraries(gc2cl_solver_cl_tests PRIVATE gc2cl_cl_test_main gc2cl::solver Catch2::Catch2)
gc2cl_warnings(gc2cl_solver_cl_tests)
catch_discover_tests(gc2cl_solver_cl_tests TEST_PREFIX "runtime.solver."
                     PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
endif()

if(TARGET gc2cl_fft)
add_executable(gc2cl_fft_cl_tests cl_fft_test.cc asan_defaults_no_dtls.cc)
target_compile_definitions(gc2cl_fft_cl_tests PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels")
target_link_libraries(gc2cl_fft_cl_tests PRIVATE gc2cl_cl_test_main gc2cl::fft Catch2::Catch2)
gc2cl_warnings(gc2cl_fft_cl_tests)
catch_discover_tests(gc2cl_fft_cl_tests TEST_PREFIX "runtime.fft."
                     PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
endif()

# GPU Coder's Thrust-backed scans over gc2cl::thrust, against a host loop.
add_executable(gc2cl_thrust_cl_tests cl_thrust_test.cc)
target_compile_definitions(gc2cl_thrust_cl_tests PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_TEST_KERNEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kernels")
target_link_libraries(gc2cl_thrust_cl_tests PRIVATE gc2cl_cl_test_main gc2cl::thrust Catch2::Catch2)
gc2cl_warnings(gc2cl_thrust_cl_tests)
catch_discover_tests(gc2cl_thrust_cl_tests TEST_PREFIX "runtime.thrust."
                     PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
