# gc2cl verify end to end: the Frenet export on both targets, golden exports as controls, three
# deliberately wrong rules (mutations/) that verify must catch on those same exports, determinism
# of the reference, and bad input. Each run translates, builds two executables and runs them on
# PoCL: seconds each. `sh -c '...; echo exit=$?'` lets a test pin the exit code and the message.
if(NOT TARGET gc2cl)
  return()
endif()
set(golden ${PROJECT_SOURCE_DIR}/tests/golden)
set(work ${CMAKE_CURRENT_BINARY_DIR})

# name, expected regex, then the verify arguments.
function(gc2cl_verify_test name regex)
  add_test(NAME verify:${name}
           COMMAND sh -c "\"$0\" verify \"$@\" 2>&1; echo exit=$?" $<TARGET_FILE:gc2cl> ${ARGN}
                   -o ${work}/work-${name} --report ${work}/${name}-report.json)
  set_tests_properties(verify:${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  # Without an OpenCL platform nothing can be verified: a skip, unless CI requires the device.
  if(GC2CL_DEVICE_SKIP_RETURN_CODE EQUAL 77)
    set_tests_properties(verify:${name} PROPERTIES SKIP_REGULAR_EXPRESSION
                         "no OpenCL platform: the translation cannot run")
  endif()
endfunction()

# The Frenet export: every run compares hundreds of candidate costs, and passes. --rtol, because
# OpenCL's atan2 may differ by up to 6 ulp (the spec's bound) and the costs sum many terms.
foreach(target pocl-cpu kalray-mppa-coolidge2)
  gc2cl_verify_test(frenet:${target}
    "run 0 \\(uniform, seed 1\\): pass \\(7 outputs, [0-9][0-9][0-9]+ values\\).*run 3 \\(signed, seed 1\\): pass \\(7 outputs, [0-9][0-9][0-9]+ values\\).*1/1 entry points pass, 4/4 runs.*exit=0"
    ${PROJECT_SOURCE_DIR}/frenet_case/gpucoder_export --rtol 1e-13 --target ${target})
endforeach()
# The same export under the default 4-ulp bound fails, naming the kernel: the bound is real.
gc2cl_verify_test(frenet:default-ulp-bound
  "cost_data\\[[0-9]+\\]: reference .* max [0-9]+ ulp; written by frenet_planner_kernel2 \\(frenet_planner.cu:81, translated\\).*exit=3"
  ${PROJECT_SOURCE_DIR}/frenet_case/gpucoder_export)

# Golden cases: their kernels run on PoCL against the CPU reference of their own CUDA, default
# bound. shared_barrier and nested_casts are also the controls of the mutations below. The cases
# not listed cannot be verified yet (docs/verify.md says why for each).
foreach(case boolean_cast brace_init_array complex_math_constants constant_helpers constant_memory
             device_helpers dirty_flags_error_checks external_helpers grid_stride_loop launch_2d
             mw_device_helpers namespaced_helpers nested_casts nested_launch_args overloads
             packing_kalray runtime_launch_params shared_barrier unified_memory wrapped_launch)
  gc2cl_verify_test(golden:${case} "1/1 entry points pass, 4/4 runs.*exit=0"
    ${golden}/${case}/input --include ${golden}/common)
endforeach()
# Sums whose order differs: atomicAdd's order is the device's (float total 8 ulp off on ~5e4), and
# OpenCL contracts a*b+c into an FMA in a float convolution that cancels (as nvcc does; the
# reference does not). Verified at a relative bound instead.
gc2cl_verify_test(golden:atomics_cas "1/1 entry points pass, 4/4 runs.*exit=0"
  ${golden}/atomics_cas/input --include ${golden}/common --rtol 1e-6)
gc2cl_verify_test(golden:opencl_reserved_names "1/1 entry points pass, 4/4 runs.*exit=0"
  ${golden}/opencl_reserved_names/input --include ${golden}/common --rtol 1e-5)
# cuBLAS, cuSOLVER and cuFFT calls: the reference runs loops, LAPACKE and FFTW on the host, the
# translation CLBlast, LAPACKE and clFFT on the device. FFTW and clFFT sum in different orders:
# measured up to 128 ulp, 5.3e-15 in --rtol's measure, so --rtol 1e-12 (about 190 times that).
foreach(case library_calls library_solver)
  gc2cl_verify_test(golden:${case} "1/1 entry points pass, 4/4 runs.*exit=0"
    ${golden}/${case}/input --include ${golden}/common)
endforeach()
gc2cl_verify_test(golden:library_fft "1/1 entry points pass, 4/4 runs.*exit=0"
  ${golden}/library_fft/input --include ${golden}/common --rtol 1e-12)
# Mutations: each wrong rule is caught, at the output it corrupts and the kernel that wrote it.
gc2cl_verify_test(mutation:thread-idx-axis
  "run 0 \\(uniform, seed 1\\): FAIL.*out\\[[0-9]+\\]: reference .*written by stencil_kernel1.*exit=3"
  ${golden}/shared_barrier/input --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/thread-idx-axis)
gc2cl_verify_test(mutation:dropped-barrier
  "run 0 \\(uniform, seed 1\\): FAIL.*out\\[[0-9]+\\]: reference .*written by stencil_kernel1.*exit=3"
  ${golden}/shared_barrier/input --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/dropped-barrier)
gc2cl_verify_test(mutation:dropped-cast
  "run 0 \\(uniform, seed 1\\): FAIL.*b\\[[0-9]+\\]: reference 0, translated 1;.*written by nested_kernel1.*exit=3"
  ${golden}/nested_casts/input --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/dropped-cast)

# The reference is deterministic: two verify runs with one seed give the same inputs and the
# same reference output bytes.
add_test(NAME verify:reference-deterministic
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/deterministic.sh $<TARGET_FILE:gc2cl>
                 ${golden}/shared_barrier/input ${golden}/common ${work}/deterministic)

# Bad input: a clear error, exit 2, no report.
gc2cl_verify_test(no-such-entry "error\\[GC2CL-E070\\].*no entry point 'nope' in the export.*exit=2"
  ${golden}/nested_casts/input --entry nope)
gc2cl_verify_test(no-export "error\\[GC2CL-E020\\].*export folder not found.*exit=2"
  ${work}/does-not-exist)

# A user's input file replaces the seeded inputs; one of the wrong size is refused.
add_test(NAME verify:user-inputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/user_inputs.sh $<TARGET_FILE:gc2cl>
                 ${golden}/nested_casts/input ${golden}/common ${work}/user-inputs)
set_tests_properties(verify:user-inputs PROPERTIES PASS_REGULAR_EXPRESSION
  "run 0 \\(user\\): pass \\(2 outputs, 74 values\\).*exit=0.*error\\[GC2CL-E020\\].*--inputs file has 5 bytes; 'nested' takes 296.*exit=2")

# The review page shows a verify report: given with --verify-report, or ./verify-report.json
# when it names the same export.
add_test(NAME verify:review-page
         COMMAND sh -c "rm -f verify-report.json && \"$0\" verify \"$1\" --include \"$2\" --runs 1 >/dev/null 2>&1; \"$0\" review \"$1\" -o page.html >/dev/null 2>&1 && grep -o '<section id=\"verify\">.*1 / 1' page.html"
                 $<TARGET_FILE:gc2cl> ${golden}/nested_casts/input ${golden}/common
         WORKING_DIRECTORY ${work})
set_tests_properties(verify:review-page PROPERTIES PASS_REGULAR_EXPRESSION
  "every entry point passes every run.*<code>nested</code></td><td>pass</td><td>1 / 1")
