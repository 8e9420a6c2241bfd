# The Frenet case study (FOT-4000): the GPU Coder export, the sequential baseline, the hand-written
# OpenCL port, the gc2cl translation of the export (when gc2cl is built), frenet_run and the tests.

if(GC2CL_BUILD_TESTS)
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
endif()
