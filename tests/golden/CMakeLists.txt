# Golden cases: tests/golden/<construct>/{input,expected}/, one construct each. Per case: the
# translation must equal expected/ byte for byte (golden_driver), every expected .cl must build on
# an OpenCL device (skipped without one) and every expected .cpp must compile against
# helper_runtime/include. tools/update-golden is the only way expected/ changes.
add_executable(golden_driver golden_driver.cc)
target_link_libraries(golden_driver PRIVATE gc2cl_engine)
gc2cl_warnings(golden_driver)

add_executable(cl_build_check cl_build_check.cc)
target_link_libraries(cl_build_check PRIVATE OpenCL::OpenCL)
gc2cl_warnings(cl_build_check)

set(golden_ruleset ${PROJECT_SOURCE_DIR}/rulesets/gpucoder)
set(golden_targets ${PROJECT_SOURCE_DIR}/rulesets/targets)
set(golden_device_include ${PROJECT_SOURCE_DIR}/helper_runtime/device)
set(golden_host_include ${PROJECT_SOURCE_DIR}/helper_runtime/include)

file(GLOB golden_cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT golden_cases)
foreach(case_dir IN LISTS golden_cases)
  if(NOT IS_DIRECTORY ${case_dir}/input)
    continue()
  endif()
  get_filename_component(case ${case_dir} NAME)
  add_test(NAME golden:${case}
           COMMAND golden_driver check ${case_dir} ${golden_ruleset} ${golden_targets})
  if(TARGET gc2cl)
    add_test(NAME golden-cli:${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.sh $<TARGET_FILE:gc2cl> ${case_dir}
                     ${CMAKE_CURRENT_BINARY_DIR}/cli/${case})
  endif()
  file(GLOB case_cl CONFIGURE_DEPENDS ${case_dir}/expected/*.cl)
  if(case_cl)
    add_test(NAME golden-cl:${case}
             COMMAND cl_build_check ${golden_device_include} ${case_cl})
    set_tests_properties(golden-cl:${case} PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
  endif()
  file(GLOB case_cpp CONFIGURE_DEPENDS ${case_dir}/expected/*.cpp)
  foreach(cpp IN LISTS case_cpp)
    get_filename_component(cpp_name ${cpp} NAME)
    add_test(NAME golden-cpp:${case}/${cpp_name}
             COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall
                     -I ${case_dir}/expected -I ${CMAKE_CURRENT_SOURCE_DIR}/common
                     -I ${golden_host_include} ${cpp})
    # Cases that hold unsupported library calls are expected not to compile.
    if(EXISTS ${case_dir}/host_does_not_compile)
      set_tests_properties(golden-cpp:${case}/${cpp_name} PROPERTIES WILL_FAIL TRUE)
    endif()
  endforeach()
endforeach()

# Host/device layout identity of the packed-argument structs (argument-packing generator).
add_executable(packing_layout_gen packing_layout/packing_layout_gen.cc)
target_link_libraries(packing_layout_gen PRIVATE gc2cl_engine)
set(packing_layout_dir ${CMAKE_CURRENT_BINARY_DIR}/packing_layout)
add_custom_command(
  OUTPUT ${packing_layout_dir}/packing_layout.h ${packing_layout_dir}/packing_layout.cl
  COMMAND ${CMAKE_COMMAND} -E make_directory ${packing_layout_dir}
  COMMAND packing_layout_gen ${packing_layout_dir}
  DEPENDS packing_layout_gen
  COMMENT "Generating the packed-argument layout cases")
add_executable(packing_layout_test packing_layout/packing_layout_test.cc
                                   ${packing_layout_dir}/packing_layout.h)
target_include_directories(packing_layout_test PRIVATE ${packing_layout_dir})
target_link_libraries(packing_layout_test PRIVATE OpenCL::OpenCL)
add_test(NAME packing-layout-host-vs-device
         COMMAND packing_layout_test ${packing_layout_dir}/packing_layout.cl)
set_tests_properties(packing-layout-host-vs-device PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})

# docs/supported-constructs.md is generated from the rules' status fields: it must be current.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # tools/setup.sh installs PyYAML (python3-yaml): without it the check fails, it never skips.
  add_test(NAME supported-constructs-table-fresh
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen-supported-table --check)
endif()

# Cases with a run_main.cc also run: the expected .cpp linked with the helper runtime, the expected
# .cl loaded from expected/ (GC2CL_KERNEL_DIR), results checked against the CUDA semantics.
if(TARGET gc2cl_runtime)
  foreach(case_dir IN LISTS golden_cases)
    if(NOT EXISTS ${case_dir}/run_main.cc)
      continue()
    endif()
    get_filename_component(case ${case_dir} NAME)
    file(GLOB run_cpp CONFIGURE_DEPENDS ${case_dir}/expected/*.cpp)
    add_executable(golden_run_${case} ${case_dir}/run_main.cc ${run_cpp})
    target_include_directories(golden_run_${case} PRIVATE ${case_dir}/expected
                               ${CMAKE_CURRENT_SOURCE_DIR}/common)
    target_link_libraries(golden_run_${case} PRIVATE gc2cl_runtime)
    # The library emulations, where built: a case links only the archive members it calls.
    foreach(lib gc2cl_blas gc2cl_solver gc2cl_fft)
      if(TARGET ${lib})
        target_link_libraries(golden_run_${case} PRIVATE ${lib})
      endif()
    endforeach()
    add_test(NAME golden-run:${case} COMMAND golden_run_${case})
    set_tests_properties(golden-run:${case} PROPERTIES
                         ENVIRONMENT "GC2CL_KERNEL_DIR=${case_dir}/expected"
                         SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
  endforeach()
endif()

# The golden cases whose kernels declare __local arrays: PoCL must give each work-group its own.
if(TARGET gc2cl_runtime)
  set(local_array_runs)
  foreach(case atomics_widths helper_address_spaces shared_barrier warp_primitives warp_reduction)
    list(APPEND local_array_runs $<TARGET_FILE:golden_run_${case}> ${CMAKE_CURRENT_SOURCE_DIR}/${case}/expected)
  endforeach()
  add_test(NAME pocl-local-arrays-per-work-group
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pocl_local_arrays.sh ${local_array_runs})
  set_tests_properties(pocl-local-arrays-per-work-group PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
endif()

# Kernels that break a .cl's OpenCL build are found and cut (for --check), on a real compiler.
add_executable(build_isolation_test build_isolation/build_isolation_test.cc)
target_link_libraries(build_isolation_test PRIVATE gc2cl_engine OpenCL::OpenCL)
add_test(NAME build-isolation-on-device COMMAND build_isolation_test ${golden_device_include})
set_tests_properties(build-isolation-on-device PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})
