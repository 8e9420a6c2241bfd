# The Frenet case study (FOT-4000): the GPU Coder export, the sequential baseline, the hand-written
# OpenCL port, the gc2cl translation of the export (when gc2cl is built), frenet_run and the tests.

# Shared scenario, driver, comparison and the entry-point adapter.
add_library(frenet_common STATIC
  common/frenet_scenario.cc
  common/frenet_driver.cc
  common/frenet_compare.cc
  common/entry_point_planner.cc)
target_include_directories(frenet_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
gc2cl_warnings(frenet_common)

# The sequential baseline (Embedded Coder style).
add_library(frenet_baseline STATIC baseline/frenet_baseline.cc)
target_include_directories(frenet_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/baseline)
gc2cl_warnings(frenet_baseline)

# The hand-written OpenCL port; its kernel source is embedded in the library.
set(frenet_cl ${CMAKE_CURRENT_SOURCE_DIR}/opencl_handwritten/frenet_candidates.cl)
file(READ ${frenet_cl} FRENET_CL_SOURCE)
configure_file(opencl_handwritten/frenet_candidates_cl.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/frenet_candidates_cl.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${frenet_cl})
add_library(frenet_handwritten STATIC opencl_handwritten/handwritten_planner.cc)
target_include_directories(frenet_handwritten
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/opencl_handwritten
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(frenet_handwritten PUBLIC frenet_common PRIVATE OpenCL::OpenCL)
gc2cl_warnings(frenet_handwritten)

# frenet_translate(<lib> <out-subdir> <gc2cl target>): translates gpucoder_export/ with the
# just-built gc2cl at build time and compiles the translated host .cpp files (not the example
# main) into <lib>, linked with gc2cl_runtime. The translated .cl stays in the out dir, which the
# translated sources register with the runtime (GC2CL_KERNEL_BUILD_DIR, the third place of the
# .cl search order in docs/contracts.md; $GC2CL_KERNEL_DIR still wins).
file(GLOB frenet_export_files CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export/*.cu
     ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export/examples/*)
file(GLOB frenet_export_tus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export/*.cu)
function(frenet_translate lib out_subdir target)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${out_subdir})
  set(cpp_files "")
  foreach(tu IN LISTS frenet_export_tus)
    get_filename_component(stem ${tu} NAME_WE)
    list(APPEND cpp_files ${out_dir}/${stem}.cpp)
  endforeach()
  add_custom_command(
    OUTPUT ${cpp_files} ${out_dir}/frenet_planner.cl
    COMMAND $<TARGET_FILE:gc2cl> translate ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export
            -o ${out_dir} --target ${target} --force
    # gc2cl may leave an unchanged file untouched; the build must still see its outputs as new.
    COMMAND ${CMAKE_COMMAND} -E touch ${cpp_files} ${out_dir}/frenet_planner.cl
    DEPENDS gc2cl ${frenet_export_files}
    COMMENT "gc2cl: translating the Frenet export for ${target}"
    VERBATIM)
  add_library(${lib} STATIC ${cpp_files} ${CMAKE_CURRENT_SOURCE_DIR}/run/translated_planner.cc)
  target_include_directories(${lib} PUBLIC ${out_dir})
  target_compile_definitions(${lib} PRIVATE GC2CL_KERNEL_BUILD_DIR="${out_dir}"
                                            FRENET_TRANSLATED_OPENCL=1)
  target_link_libraries(${lib} PUBLIC gc2cl_runtime frenet_common OpenCL::OpenCL)
endfunction()

set(frenet_have_translated OFF)
set(frenet_have_kalray OFF)
if(TARGET gc2cl AND TARGET gc2cl_runtime)
  frenet_translate(frenet_translated translated_pocl pocl-cpu)
  set(frenet_have_translated ON)
  if(EXISTS ${PROJECT_SOURCE_DIR}/rulesets/targets/kalray-mppa-coolidge2.yaml)
    # The Kalray target's packed translation, run here on PoCL: it proves the packing is right.
    frenet_translate(frenet_translated_kalray translated_kalray kalray-mppa-coolidge2)
    set(frenet_have_kalray ON)
  endif()
endif()

# The planner in Simulink form (simulink_export/: a model whose MATLAB Function block GPU Coder
# exported with the ERT target, R2025b style), translated at build time like gpucoder_export/:
# the model's step function runs as the "simulink" variant, ert_main as frenet_simulink_ert_main.
set(frenet_have_simulink OFF)
if(TARGET gc2cl AND TARGET gc2cl_runtime)
  set(sim_out ${CMAKE_CURRENT_BINARY_DIR}/translated_simulink)
  file(GLOB frenet_simulink_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/simulink_export/*)
  set(sim_cpp ${sim_out}/frenet_model.cpp ${sim_out}/rt_nonfinite.cpp)
  add_custom_command(
    OUTPUT ${sim_cpp} ${sim_out}/ert_main.cpp ${sim_out}/frenet_model.cl
    COMMAND $<TARGET_FILE:gc2cl> translate ${CMAKE_CURRENT_SOURCE_DIR}/simulink_export
            -o ${sim_out} --target pocl-cpu --force
    COMMAND ${CMAKE_COMMAND} -E touch ${sim_cpp} ${sim_out}/ert_main.cpp ${sim_out}/frenet_model.cl
    DEPENDS gc2cl ${frenet_simulink_files}
    COMMENT "gc2cl: translating the Frenet Simulink (ERT) export for pocl-cpu"
    VERBATIM)
  add_library(frenet_translated_simulink STATIC ${sim_cpp}
              ${CMAKE_CURRENT_SOURCE_DIR}/run/simulink_planner.cc)
  target_include_directories(frenet_translated_simulink PRIVATE ${sim_out})
  target_compile_definitions(frenet_translated_simulink PRIVATE GC2CL_KERNEL_BUILD_DIR="${sim_out}")
  target_link_libraries(frenet_translated_simulink PUBLIC gc2cl_runtime frenet_common OpenCL::OpenCL)
  add_executable(frenet_simulink_ert_main ${sim_out}/ert_main.cpp)
  target_include_directories(frenet_simulink_ert_main PRIVATE ${sim_out})
  target_link_libraries(frenet_simulink_ert_main PRIVATE frenet_translated_simulink)
  set(frenet_have_simulink ON)
endif()

# frenet_variant_exe(<exe> <source> [translated lib]): an executable that can run every variant,
# the translated one from the given library (and the Simulink one, when it is built).
function(frenet_variant_exe exe source)
  add_executable(${exe} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/run/variants.cc)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/run)
  target_link_libraries(${exe} PRIVATE frenet_baseline frenet_handwritten frenet_common)
  if(ARGC GREATER 2)
    target_link_libraries(${exe} PRIVATE ${ARGV2})
    target_compile_definitions(${exe} PRIVATE FRENET_HAVE_TRANSLATED=1)
  else()
    target_compile_definitions(${exe} PRIVATE FRENET_HAVE_TRANSLATED=0)
  endif()
  if(frenet_have_simulink)
    target_link_libraries(${exe} PRIVATE frenet_translated_simulink)
    target_compile_definitions(${exe} PRIVATE FRENET_HAVE_SIMULINK=1)
  else()
    target_compile_definitions(${exe} PRIVATE FRENET_HAVE_SIMULINK=0)
  endif()
  gc2cl_warnings(${exe})
endfunction()

if(frenet_have_translated)
  frenet_variant_exe(frenet_run run/frenet_run.cc frenet_translated)
else()
  frenet_variant_exe(frenet_run run/frenet_run.cc)
endif()

# frenet_bench (bench/frenet_bench.cc): latency, profiling split, cluster/wait sweeps and the
# budget sweep, each run in a child process; frenet_bench_kalray is the same program linked with
# the Kalray target's packed translation (the parent runs it for --target kalray-mppa-coolidge2).
if(GC2CL_BUILD_BENCHES)
  if(frenet_have_translated)
    frenet_variant_exe(frenet_bench bench/frenet_bench.cc frenet_translated)
    if(frenet_have_kalray)
      frenet_variant_exe(frenet_bench_kalray bench/frenet_bench.cc frenet_translated_kalray)
      target_compile_definitions(frenet_bench_kalray PRIVATE
                                 FRENET_BENCH_TARGET="kalray-mppa-coolidge2")
      add_dependencies(frenet_bench frenet_bench_kalray)
    endif()
  else()
    frenet_variant_exe(frenet_bench bench/frenet_bench.cc)
  endif()
endif()

# frenet_case/translated/: the checked-in gc2cl output (review copy). Refresh it with the
# just-built gc2cl: cmake --build <build> --target frenet_translated_refresh
if(TARGET gc2cl)
  add_custom_target(frenet_translated_refresh
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/translated_fresh.sh refresh $<TARGET_FILE:gc2cl>
            ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export ${CMAKE_CURRENT_SOURCE_DIR}/translated
    DEPENDS gc2cl
    COMMENT "gc2cl: refreshing frenet_case/translated/"
    VERBATIM)
endif()

if(NOT GC2CL_BUILD_TESTS)
  return()
endif()

# The export must stay valid CUDA: compile every .cu with nvcc -c (skipped when nvcc is absent).
find_program(FRENET_NVCC nvcc PATHS /usr/local/cuda/bin)
if(NOT FRENET_NVCC)
  set(FRENET_NVCC "")
endif()
add_test(NAME frenet_export_nvcc_compile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/nvcc_compile.sh "${FRENET_NVCC}"
                 ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests/nvcc_stubs
                 ${CMAKE_CURRENT_BINARY_DIR}/nvcc_objects)
set_tests_properties(frenet_export_nvcc_compile PROPERTIES
                     SKIP_RETURN_CODE ${GC2CL_SKIP_RETURN_CODE} LABELS "frenet;nvcc")
add_test(NAME frenet_simulink_export_nvcc_compile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/nvcc_compile.sh "${FRENET_NVCC}"
                 ${CMAKE_CURRENT_SOURCE_DIR}/simulink_export
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests/nvcc_stubs
                 ${CMAKE_CURRENT_BINARY_DIR}/nvcc_objects_simulink)
set_tests_properties(frenet_simulink_export_nvcc_compile PROPERTIES
                     SKIP_RETURN_CODE ${GC2CL_SKIP_RETURN_CODE} LABELS "frenet;nvcc")

# Unit tests: the scenario data and the baseline's scenario facts (spec §2.4), the comparison.
add_executable(frenet_unit_tests tests/frenet_scenario_test.cc tests/frenet_compare_test.cc)
gc2cl_link_catch_main(frenet_unit_tests)
target_include_directories(frenet_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/run)
target_link_libraries(frenet_unit_tests PRIVATE frenet_baseline frenet_common Catch2::Catch2)
catch_discover_tests(frenet_unit_tests TEST_PREFIX "frenet/" PROPERTIES LABELS frenet)

# Differential tests (spec §5): each variant against the baseline, open and closed loop, at 4,000
# and 8,000 candidates. Exit 77 = skipped (no OpenCL device, variant not built).
function(frenet_diff_tests exe variant label)
  foreach(candidates 4000 8000)
    foreach(mode open closed)
      set(name frenet_diff_${label}_${mode}_${candidates})
      add_test(NAME ${name} COMMAND ${exe} ${variant} ${candidates} 45 ${mode})
      set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE}
                                              LABELS "frenet;differential")
    endforeach()
  endforeach()
endfunction()

if(frenet_have_translated)
  frenet_variant_exe(frenet_diff tests/frenet_diff.cc frenet_translated)
  frenet_diff_tests(frenet_diff translated translated)
  # The translation spread over two sub-devices: 4,000 candidates are 8 work-groups of 512 (and
  # kernel 1 one group, fewer than the sub-devices), 26,000 an odd 51, which is not padded.
  foreach(candidates 4000 26000)
    set(name frenet_diff_translated_2clusters_closed_${candidates})
    # Skipped where the CPU device cannot be split in two (fewer than 2 cores); in CI, where a
    # device is required, a skip fails.
    add_test(NAME ${name} COMMAND sh -c "[ $(nproc) -ge 2 ] || exit ${GC2CL_SKIP_RETURN_CODE}; exec \"$0\" translated ${candidates} 45 closed"
                                $<TARGET_FILE:frenet_diff>)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "GC2CL_CLUSTERS=2"
                                            SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE}
                                            LABELS "frenet;differential")
  endforeach()
else()
  frenet_variant_exe(frenet_diff tests/frenet_diff.cc)
  add_test(NAME frenet_run_translated_not_built
           COMMAND frenet_run --variant translated --cycles 1)
  set_tests_properties(frenet_run_translated_not_built PROPERTIES LABELS frenet
                       PASS_REGULAR_EXPRESSION "translated variant not built")
endif()
frenet_diff_tests(frenet_diff handwritten handwritten)
if(frenet_have_simulink)
  frenet_diff_tests(frenet_diff simulink simulink)
  # The export's own ert_main, translated: steps the model every 100 ms (3 steps here).
  add_test(NAME frenet_simulink_ert_main COMMAND frenet_simulink_ert_main 3)
  set_tests_properties(frenet_simulink_ert_main PROPERTIES LABELS frenet
                       PASS_REGULAR_EXPRESSION "step 2: winner [1-9][0-9]* of 4000, [1-9][0-9]* feasible")
endif()
if(frenet_have_kalray)
  frenet_variant_exe(frenet_diff_kalray tests/frenet_diff.cc frenet_translated_kalray)
  frenet_diff_tests(frenet_diff_kalray translated translated_kalray)
endif()

# The export itself, run on the CPU: its launches rewritten into sequential loops over blocks and
# threads (tests/export_emulation/), checked against the baseline like any variant. This tests the
# export's arithmetic independently of gc2cl.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(emu_dir ${CMAKE_CURRENT_BINARY_DIR}/export_emulated)
  set(emu_cpp "")
  foreach(tu IN LISTS frenet_export_tus)
    get_filename_component(stem ${tu} NAME_WE)
    list(APPEND emu_cpp ${emu_dir}/${stem}.cpp)
  endforeach()
  set(emu_script ${CMAKE_CURRENT_SOURCE_DIR}/tests/export_emulation/emulate_export.py)
  add_custom_command(
    OUTPUT ${emu_cpp}
    COMMAND Python3::Interpreter ${emu_script} ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export ${emu_dir}
    DEPENDS ${emu_script} ${frenet_export_files}
    COMMENT "Rewriting the Frenet export for CPU emulation"
    VERBATIM)
  add_library(frenet_export_emulated STATIC ${emu_cpp} ${CMAKE_CURRENT_SOURCE_DIR}/run/translated_planner.cc)
  target_include_directories(frenet_export_emulated PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/tests/export_emulation ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export)
  target_link_libraries(frenet_export_emulated PUBLIC frenet_common)
  frenet_variant_exe(frenet_diff_export_emulated tests/frenet_diff.cc frenet_export_emulated)
  frenet_diff_tests(frenet_diff_export_emulated translated export_emulated)
endif()

# frenet_run end to end: --dump-states from the baseline, --open-loop into the hand port, traces equal.
add_test(NAME frenet_run_open_loop_trace_handwritten
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/trace_open_loop.sh $<TARGET_FILE:frenet_run>
                 handwritten 4000 ${CMAKE_CURRENT_BINARY_DIR}/trace_open_loop)
set_tests_properties(frenet_run_open_loop_trace_handwritten PROPERTIES
                     SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE} LABELS frenet)

# frenet_run's trace format, checked on the baseline's first cycles.
add_test(NAME frenet_run_trace_format COMMAND frenet_run --variant baseline --cycles 2 --trace)
set_tests_properties(frenet_run_trace_format PROPERTIES LABELS frenet PASS_REGULAR_EXPRESSION
  "^cycle=0 winner=[0-9]+ cost=[-0-9.e+]+ feasible=[0-9]+\ncycle=1 winner=[0-9]+ cost=[-0-9.e+]+ feasible=[0-9]+\n$")

# The checked-in translation is what this gc2cl emits, byte for byte.
if(TARGET gc2cl)
  add_test(NAME frenet_translated_checked_in_fresh
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/translated_fresh.sh check $<TARGET_FILE:gc2cl>
                   ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder_export ${CMAKE_CURRENT_SOURCE_DIR}/translated)
  set_tests_properties(frenet_translated_checked_in_fresh PROPERTIES LABELS "frenet;golden")
endif()
