# The CPU reference (header-only, helper_runtime/reference): the launch emulation (fibers, barriers,
# shuffles, launch checks, determinism and speed) and the host cuFFT/cuBLAS/cuSOLVER.
if(NOT TARGET Catch2::Catch2)
  find_package(Catch2 2.13 REQUIRED)
endif()
add_executable(gc2cl_reference_tests reference_launch_test.cc)
target_include_directories(gc2cl_reference_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                           ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
target_link_libraries(gc2cl_reference_tests PRIVATE Catch2::Catch2)
gc2cl_link_catch_main(gc2cl_reference_tests)
gc2cl_warnings(gc2cl_reference_tests)
catch_discover_tests(gc2cl_reference_tests TEST_PREFIX "reference.")
add_test(NAME reference:unmarked-barrier-fails
         COMMAND sh -c "GC2CL_REF_TEST_UNMARKED=1 \"$0\" '*unmarked*' 2>&1; echo exit=$?"
                 $<TARGET_FILE:gc2cl_reference_tests>)
set_tests_properties(reference:unmarked-barrier-fails PROPERTIES PASS_REGULAR_EXPRESSION
                     "a barrier or warp primitive in a kernel not marked cooperative.*exit=70")
add_test(NAME reference:host-pointer-fails
         COMMAND sh -c "GC2CL_REF_TEST_HOST_POINTER=1 \"$0\" '*host pointer*' 2>&1; echo exit=$?"
                 $<TARGET_FILE:gc2cl_reference_tests>)
set_tests_properties(reference:host-pointer-fails PROPERTIES PASS_REGULAR_EXPRESSION
                     "kernel scale: argument 0 is not device memory.*exit=70")

# The MEX stand-in: MATLAB callbacks build, and a run that reaches one stops as "not compared".
add_executable(gc2cl_mex_standin_test mex_standin_test.cc)
target_include_directories(gc2cl_mex_standin_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../mex)
gc2cl_warnings(gc2cl_mex_standin_test)
add_test(NAME reference:mex-standin-without-matlab COMMAND gc2cl_mex_standin_test)
add_test(NAME reference:mex-standin-matlab-callback-not-compared
         COMMAND sh -c "\"$0\" feval 2>&1; echo exit=$?" $<TARGET_FILE:gc2cl_mex_standin_test>)
set_tests_properties(reference:mex-standin-matlab-callback-not-compared PROPERTIES PASS_REGULAR_EXPRESSION
                     "calls into MATLAB \\(emlrtCreateDoubleScalar\\), which a run outside MATLAB cannot do\nexit=76")

# The host libraries, against hand-worked answers; FFTW and LAPACKE come from tools/setup.sh.
find_library(GC2CL_FFTW3 fftw3)
find_library(GC2CL_FFTW3F fftw3f)
find_library(GC2CL_LAPACKE lapacke)
if(GC2CL_FFTW3 AND GC2CL_FFTW3F AND GC2CL_LAPACKE)
  add_executable(gc2cl_reference_library_tests reference_libraries_test.cc)
  target_include_directories(gc2cl_reference_library_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                             ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
  target_link_libraries(gc2cl_reference_library_tests PRIVATE Catch2::Catch2 ${GC2CL_FFTW3} ${GC2CL_FFTW3F}
                        ${GC2CL_LAPACKE})
  gc2cl_link_catch_main(gc2cl_reference_library_tests)
  gc2cl_warnings(gc2cl_reference_library_tests)
  catch_discover_tests(gc2cl_reference_library_tests TEST_PREFIX "reference.")
else()
  message(STATUS "FFTW3 or LAPACKE not found: the reference's library tests are not built")
endif()
