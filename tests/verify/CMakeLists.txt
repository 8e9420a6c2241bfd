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

# The Frenet export: every run compares hundreds of candidate costs, and passes under the default
# 4-ulp bound (bit for bit, measured): the targets forbid FMA contraction (fp_contract: false).
foreach(target pocl-cpu kalray-mppa-coolidge2)
  gc2cl_verify_test(frenet:${target}
    "run 0 \\(uniform, seed 1\\): pass \\(7 outputs, [0-9][0-9][0-9]+ values\\).*run 3 \\(signed, seed 1\\): pass \\(7 outputs, [0-9][0-9][0-9]+ values\\).*1/1 entry points pass, 4/4 runs.*exit=0"
    ${PROJECT_SOURCE_DIR}/frenet_case/gpucoder_export --target ${target})
endforeach()
# With contraction allowed (as nvcc --fmad=true) the costs' sums round otherwise and the bound
# catches it, naming the kernel: the bound is real.
gc2cl_verify_test(frenet:fp-contract-outside-bound
  "cost_data\\[[0-9]+\\]: reference .* max [0-9]+ ulp; written by frenet_planner_kernel2 \\(frenet_planner.cu:81, translated\\).*exit=3"
  ${PROJECT_SOURCE_DIR}/frenet_case/gpucoder_export
  --target ${CMAKE_CURRENT_SOURCE_DIR}/targets/pocl-cpu-fp-contract.yaml)

# Golden cases: their kernels run on PoCL against the CPU reference of their own CUDA, default
# bound. shared_barrier and nested_casts are also the controls of the mutations below. The cases
# not listed cannot be verified yet (docs/verify.md says why for each).
foreach(case atomics_widths boolean_cast brace_init_array complex_math_constants
             constant_helpers constant_memory device_helpers dirty_flags_error_checks
             external_helpers grid_stride_loop half_storage launch_2d mw_device_helpers
             namespaced_helpers nested_casts nested_launch_args opencl_reserved_names overloads
             packing_kalray resident_emx runtime_launch_params shared_barrier unified_memory
             wrapped_launch)
  gc2cl_verify_test(golden:${case} "1/1 entry points pass, 4/4 runs.*exit=0"
    ${golden}/${case}/input --include ${golden}/common)
endforeach()
# A float atomicAdd total of 10,000 values (~5e4): the order of the additions is the device's, and
# every order is CUDA-correct, so the last bits vary from run to run (measured: equal, 7 ulp, and
# 14 ulp = 1.1e-6 relative in a CI run under ASan). Rounding in a random order is a random walk of
# about u * sqrt(n) * the partial sums' size, 3e-6 relative here: the bound is ten times that,
# still under one lost or doubled addition of any value above 1.5.
gc2cl_verify_test(golden:atomics_cas "1/1 entry points pass, 4/4 runs.*exit=0"
  ${golden}/atomics_cas/input --include ${golden}/common --rtol 3e-5)
# emxArray inputs and outputs, a *_data + *_size input, an internal function (its own header, not
# the project's: not an entry point).
gc2cl_verify_test(golden:variable_size_io
  "weigh run 0 \\(uniform, seed 1\\): pass \\(2 outputs, [0-9][0-9]+ values\\).*weigh run 3 \\(signed, seed 1\\): pass.*1/1 entry points pass, 4/4 runs.*exit=0"
  ${golden}/variable_size_io/input --include ${golden}/common)
# An entry point built for gpuArray I/O: its arrays go to the kernel as they are (device pointers).
gc2cl_verify_test(golden:device_pointer_params "1/1 entry points pass, 4/4 runs.*exit=0"
  ${golden}/device_pointer_params/input --include ${golden}/common)
# The zeros run divides by an input of 0 in the host code: undefined, so that run is "not
# compared" (never a pass) and the other three must pass.
foreach(case warp_primitives warp_reduction)
  gc2cl_verify_test(golden:${case}
    "run 1 \\(zeros, seed 1\\): not compared: gc2cl reference: integer division by zero in the export's host code.*run 3 \\(signed, seed 1\\): pass.*1/1 entry points pass, 3/4 runs.*exit=0"
    ${golden}/${case}/input --include ${golden}/common)
endforeach()
# With n < 0 (the signed run) the host allocates nothing and launches (2^32 + n + 63) / 64 blocks
# on those pointers: undefined on CUDA, and hours of fibers in the reference. The first three runs.
gc2cl_verify_test(golden:helper_address_spaces "1/1 entry points pass, 3/3 runs.*exit=0"
  ${golden}/helper_address_spaces/input --include ${golden}/common --runs 3)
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
