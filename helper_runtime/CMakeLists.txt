# helper_runtime: the CUDA-runtime and MathWorks-utility emulation translated host code links.
#   gc2cl_runtime_core  pure C++ (pointer table, address space, memory API over a backend seam,
#                       launch geometry, config, profile aggregation): unit-tested without OpenCL.
#   gc2cl_runtime       + the OpenCL backend (context, queues, programs, launch). Alias gc2cl::runtime.
set(GC2CL_DEVICE_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/device CACHE INTERNAL
    "gc2cl_device.h folder, put on the -I path of every program the runtime builds")

add_library(gc2cl_runtime_core STATIC
  src/address_space.cc
  src/block_structure_scan.cc
  src/cl_errors.cc
  src/cuda_error_names.cc
  src/device_memory.cc
  src/error_state.cc
  src/idle_buffers.cc
  src/launch_geometry.cc
  src/pointer_table.cc
  src/profile_stats.cc
  src/runtime_config.cc
  src/worker_pinning.cc
)
target_include_directories(gc2cl_runtime_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# cl_errors.cc reads the OpenCL status constants from CL/cl.h; nothing links OpenCL here.
target_include_directories(gc2cl_runtime_core PRIVATE
                           $<TARGET_PROPERTY:OpenCL::OpenCL,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(gc2cl_runtime_core PRIVATE CL_TARGET_OPENCL_VERSION=120)
set_target_properties(gc2cl_runtime_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
gc2cl_warnings(gc2cl_runtime_core)

add_library(gc2cl_runtime STATIC
  src/cl_context.cc
  src/cl_memory.cc
  src/cuda_api.cc
  src/launch.cc
  src/managed_memory.cc
  src/program_cache.cc
  src/runtime.cc
  src/streams_events.cc
  src/wait.cc
)
add_library(gc2cl::runtime ALIAS gc2cl_runtime)
target_include_directories(gc2cl_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(gc2cl_runtime PRIVATE CL_TARGET_OPENCL_VERSION=120
                           GC2CL_DEVICE_INCLUDE_DIR="${GC2CL_DEVICE_INCLUDE_DIR}")
# An out-dir project that builds the runtime itself may name its kernel folder at build time
# (third place in the .cl search order of docs/contracts.md).
if(GC2CL_KERNEL_BUILD_DIR)
  target_compile_definitions(gc2cl_runtime PRIVATE GC2CL_KERNEL_BUILD_DIR="${GC2CL_KERNEL_BUILD_DIR}")
endif()
target_link_libraries(gc2cl_runtime PUBLIC gc2cl_runtime_core OpenCL::OpenCL Threads::Threads
                                    ${CMAKE_DL_LIBS})
set_target_properties(gc2cl_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
gc2cl_warnings(gc2cl_runtime)


# The library emulations, one target each so that an export links only the libraries it calls:
#   gc2cl::blas    cuBLAS over CLBlast          (cublas_v2.h, MWCUBLASUtils.hpp)
#   gc2cl::fft     cuFFT over clFFT             (cufft.h, MWCUFFTPlanManager.hpp)
#   gc2cl::solver  cuSOLVER dense over LAPACKE  (cusolverDn.h, MWCUSOLVERUtils.hpp)
# All three reach the runtime through gc2cl_library_bridge (src/libs/library_bridge.h).
add_library(gc2cl_library_bridge STATIC src/libs/library_bridge.cc)
target_include_directories(gc2cl_library_bridge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(gc2cl_library_bridge PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(gc2cl_library_bridge PUBLIC gc2cl_runtime)
set_target_properties(gc2cl_library_bridge PROPERTIES POSITION_INDEPENDENT_CODE ON)
gc2cl_warnings(gc2cl_library_bridge)

# Each is built where its library is installed (tools/setup.sh installs all three); an out-dir that
# calls a missing one fails at configure time, naming the target.
find_package(PkgConfig REQUIRED)
find_package(CLBlast QUIET)
if(CLBlast_FOUND)
add_library(gc2cl_blas STATIC
  src/libs/blas_call.cc
  src/libs/blas_handle.cc
  src/libs/blas_level1.cc
  src/libs/blas_level23.cc
  src/libs/mw_cublas_utils.cc
)
add_library(gc2cl::blas ALIAS gc2cl_blas)
target_link_libraries(gc2cl_blas PUBLIC gc2cl_library_bridge PRIVATE clblast)
set_target_properties(gc2cl_blas PROPERTIES POSITION_INDEPENDENT_CODE ON)
gc2cl_warnings(gc2cl_blas)
else()
  message(STATUS "CLBlast not found: gc2cl::blas (cuBLAS emulation) is not built")
endif()

pkg_check_modules(LAPACKE QUIET IMPORTED_TARGET lapacke)
if(LAPACKE_FOUND)
add_library(gc2cl_solver STATIC
  src/libs/cusolver_api.cc
  src/libs/mw_cusolver_utils.cc
  src/libs/solver_lapacke.cc
)
add_library(gc2cl::solver ALIAS gc2cl_solver)
target_link_libraries(gc2cl_solver PUBLIC gc2cl_library_bridge PRIVATE PkgConfig::LAPACKE)
set_target_properties(gc2cl_solver PROPERTIES POSITION_INDEPENDENT_CODE ON)
gc2cl_warnings(gc2cl_solver)
else()
  message(STATUS "LAPACKE not found: gc2cl::solver (cuSOLVER emulation) is not built")
endif()

find_package(clFFT QUIET)
if(clFFT_FOUND)
add_library(gc2cl_fft STATIC
  src/libs/fft_layout.cc
  src/libs/fft_plans.cc
)
add_library(gc2cl::fft ALIAS gc2cl_fft)
target_include_directories(gc2cl_fft PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gc2cl_fft PUBLIC gc2cl_library_bridge PRIVATE clFFT)
set_target_properties(gc2cl_fft PROPERTIES POSITION_INDEPENDENT_CODE ON)
gc2cl_warnings(gc2cl_fft)
else()
  message(STATUS "clFFT not found: gc2cl::fft (cuFFT emulation) is not built")
endif()

# gc2cl::thrust: GPU Coder's Thrust-backed utilities (MWScanUtility.h) over OpenCL kernels of its
# own, and Boost.Compute (header-only, Debian's libboost-dev) where it is installed.
add_library(gc2cl_thrust STATIC src/libs/thrust_scan.cc src/libs/thrust_sort.cc)
add_library(gc2cl::thrust ALIAS gc2cl_thrust)
target_include_directories(gc2cl_thrust PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gc2cl_thrust PUBLIC gc2cl_library_bridge)
set_target_properties(gc2cl_thrust PROPERTIES POSITION_INDEPENDENT_CODE ON)
gc2cl_warnings(gc2cl_thrust)

# `gc2cl verify` links a translation that calls one of these emulations with it and the system
# library it runs on (engine/verify/executables.cc), "archive,-lsystem" per built emulation, then the
# bridge; gc2cl depends on them so that they are current whenever it is.
if(TARGET gc2cl_engine)
  set(emulations "")
  foreach(pair gc2cl_blas:clblast gc2cl_solver:lapacke gc2cl_fft:clFFT gc2cl_thrust:)
    string(REPLACE ":" ";" pair "${pair}")
    list(GET pair 0 target)
    list(LENGTH pair parts)
    set(system "")
    if(parts GREATER 1)
      list(GET pair 1 system)
    endif()
    if(TARGET ${target} AND system)
      string(APPEND emulations "$<TARGET_FILE:${target}>,-l${system}|")
    elseif(TARGET ${target})
      string(APPEND emulations "$<TARGET_FILE:${target}>|")
      if(TARGET gc2cl)
        add_dependencies(gc2cl ${target})
      endif()
    endif()
  endforeach()
  target_compile_definitions(gc2cl_engine PRIVATE
    "GC2CL_LIBRARY_EMULATIONS=\"${emulations}$<TARGET_FILE:gc2cl_library_bridge>\"")
endif()

# Benchmarks belong to gc2cl's own build, not to an out-dir project that builds the runtime.
if(PROJECT_NAME STREQUAL "gc2cl" AND GC2CL_BUILD_BENCHES)
  add_subdirectory(bench)
endif()
if(GC2CL_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(reference/tests)
endif()
