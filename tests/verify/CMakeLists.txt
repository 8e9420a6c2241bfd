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
    "run 0 \\(uniform, seed 1\\): pass \\(7 outputs, [0-9][0-9][0-9]+ values\\).*run 3 \\(signed, seed 1\\): pass \\(7 outputs, [0-9][0-9][0-9]+ values\\).*1/1 entry points pass, 4/4 runs; kernels exercised 2/2 \\(100%\\); [1-9][0-9][0-9][0-9]+ values compared.*exit=0"
    ${PROJECT_SOURCE_DIR}/frenet_case/gpucoder_export --target ${target})
endforeach()
# The same planner as a Simulink model exported with the ERT target: no arguments, its root
# inports and outports in frenet_model_U / frenet_model_Y, stepped once per run.
gc2cl_verify_test(frenet:simulink
  "verify frenet_model run 0 \\(uniform, seed 1\\): pass \\(7 outputs, [0-9]+ values\\); 2 kernels launched.*1/1 entry points pass, 4/4 runs; kernels exercised 2/2 \\(100%\\); [1-9][0-9][0-9][0-9][0-9]+ values compared.*exit=0"
  ${PROJECT_SOURCE_DIR}/frenet_case/simulink_export)
# With contraction allowed (as nvcc --fmad=true) the costs' sums round otherwise and the 4-ulp bound
# (--ulp 4, the ulp mode alone) catches it, naming the kernel: the bound is real. (The default
# accuracy mode lets through what stays within twice the reference's own rounding error; two
# costs near zero in the signed run are still outside it, docs/verify.md.)
gc2cl_verify_test(frenet:fp-contract-outside-bound
  "cost_data\\[[0-9]+\\]: reference .* max [0-9]+ ulp; written by frenet_planner_kernel2 \\(frenet_planner.cu:81, translated\\).*exit=3"
  ${PROJECT_SOURCE_DIR}/frenet_case/gpucoder_export
  --target ${CMAKE_CURRENT_SOURCE_DIR}/targets/pocl-cpu-fp-contract.yaml --ulp 4)

# A golden case's summary: every entry point passes, RUNS runs compared and passed, every kernel
# of the export launched (KERNELS = K/K), and at least 10^(DIGITS-1) values compared: a pass that
# compared nothing, or ran no kernel, cannot satisfy it.
function(gc2cl_verify_golden case runs kernels digits)
  set(values "[1-9]")
  foreach(i RANGE 2 ${digits})
    string(APPEND values "[0-9]")
  endforeach()
  if(kernels STREQUAL "0/0")
    set(coverage "kernels exercised 0/0 \\(0%\\)")
  else()
    set(coverage "kernels exercised ${kernels} \\(100%\\)")
  endif()
  gc2cl_verify_test(golden:${case}
    "1/1 entry points pass, ${runs} runs; ${coverage}; ${values}[0-9]* values compared.*exit=0"
    ${golden}/${case}/input --include ${golden}/common ${ARGN})
endfunction()

# Golden cases: their kernels run on PoCL against the CPU reference of their own CUDA, default
# bound. shared_barrier and nested_casts are also the controls of the mutations below. The cases
# not listed cannot be verified yet (docs/verify.md says why for each). A run that compares no
# value or launches no kernel (the zeros run of an export sized by its inputs, a signed run with a
# negative count) is "not compared", so such cases pass fewer than 4 runs; docs/verify.md lists why.
#                     case                     runs  kernels  value digits
gc2cl_verify_golden(atomics_widths           2/4   1/1      5)
gc2cl_verify_golden(boolean_cast             4/4   1/1      4)
gc2cl_verify_golden(brace_init_array         3/4   1/1      3)
gc2cl_verify_golden(complex_math_constants   4/4   1/1      4)
gc2cl_verify_golden(constant_helpers         1/4   2/2      5)
gc2cl_verify_golden(constant_memory          4/4   1/1      4)
gc2cl_verify_golden(device_helpers           4/4   1/1      4)
gc2cl_verify_golden(dirty_flags_error_checks 4/4   1/1      4)
gc2cl_verify_golden(external_helpers         2/4   1/1      5)
gc2cl_verify_golden(grid_stride_loop         1/4   1/1      1)
gc2cl_verify_golden(half_storage             3/4   5/5      5)
gc2cl_verify_golden(launch_2d                4/4   1/1      7)
gc2cl_verify_golden(mw_device_helpers        4/4   1/1      3)
gc2cl_verify_golden(namespaced_helpers       4/4   1/1      3)
gc2cl_verify_golden(nested_casts             4/4   1/1      3)
gc2cl_verify_golden(nested_launch_args       4/4   1/1      4)
gc2cl_verify_golden(opencl_reserved_names    4/4   2/2      5)
gc2cl_verify_golden(overloads                4/4   1/1      5)
gc2cl_verify_golden(packing_kalray           4/4   1/1      4 --target kalray-mppa-coolidge2)
gc2cl_verify_golden(resident_emx             3/4   1/1      4)
gc2cl_verify_golden(runtime_launch_params    4/4   2/2      5)
gc2cl_verify_golden(shared_barrier           4/4   1/1      5)
gc2cl_verify_golden(unified_memory           4/4   2/2      4)
gc2cl_verify_golden(wrapped_launch           4/4   2/2      4)
# Struct parameters: a Simulink bus by const pointer whose array field's extent is a macro
# (type_closure), a struct output with scalar and array fields beside device symbols
# (device_symbols: its zeros and signed runs launch nothing, n <= 0).
gc2cl_verify_golden(type_closure             4/4   2/2      3)
gc2cl_verify_golden(device_symbols           2/4   1/1      2)
# Simulink ERT shapes (R2025b): emxArrays by value whose type names carry the model's suffix (one
# cut short), includes inside extern "C" blocks, pointer locals into a __shared__ tile read as
# float4. The zeros run's empty input launches only the tile kernel.
gc2cl_verify_golden(simulink_ert             4/4   2/2      3)
# R2023b+ dynamic arrays: coder::array<T, N> & entry parameters, coder::gpu_array<T, N> kernel
# parameters (NAME[i], NAME.size(k)), set_size(&cpu), arrayCopyCpuToGpu/GpuToCpu. The zeros run's
# empty arrays launch nothing.
gc2cl_verify_golden(coder_gpu_array          3/4   2/2      4)
# GPU Coder's Thrust-backed scans (MWScanUtility.h: mwCallThrustScan1D / NDEdge / NDOther) beside a
# kernel: the translation's OpenCL line kernel and the reference's loop both sum each line in index
# order, so every value is equal bit for bit.
gc2cl_verify_golden(thrust_scan              4/4   1/1      3)
# Its sorts with index (MWSortWithIndexUtility.h: thrustSortImplWithIndex, 'd' along rows with
# ties, 'a' along columns of integers): Boost.Compute on OpenCL against std::stable_sort.
gc2cl_verify_golden(thrust_sort              4/4   1/1      3)
# A float atomicAdd total of 10,000 values (~5e4): the order of the additions is the device's, and
# every order is CUDA-correct, so the last bits vary from run to run (measured: equal, 7 ulp, and
# 14 ulp = 1.1e-6 relative in a CI run under ASan). The default accuracy mode needs no bound of its
# own: the reference's directed-rounding runs move the total by more than that.
gc2cl_verify_golden(atomics_cas              4/4   1/1      2)
# emxArray inputs and outputs, a *_data + *_size input, an internal function (its own header, not
# the project's: not an entry point). The zeros run hands in empty arrays: nothing to compare.
gc2cl_verify_test(golden:variable_size_io
  "weigh run 0 \\(uniform, seed 1\\): pass \\(2 outputs, [0-9][0-9]+ values\\).*weigh run 1 \\(zeros, seed 1\\): not compared: compared no value.*weigh run 3 \\(signed, seed 1\\): pass.*1/1 entry points pass, 3/4 runs; kernels exercised 1/1 \\(100%\\); [1-9][0-9][0-9][0-9]+ values compared.*exit=0"
  ${golden}/variable_size_io/input --include ${golden}/common)
# An entry point built for gpuArray I/O: its arrays go to the kernel as they are (device pointers).
gc2cl_verify_golden(device_pointer_params    4/4   1/1      4)
# The zeros run divides by an input of 0 in the host code: undefined, so that run is "not
# compared" (never a pass); in warp_primitives' signed run the count is negative and no kernel runs.
gc2cl_verify_test(golden:warp_reduction
  "run 1 \\(zeros, seed 1\\): not compared: gc2cl reference: integer division by zero in the export's host code.*run 3 \\(signed, seed 1\\): pass.*1/1 entry points pass, 3/4 runs; kernels exercised 2/2 \\(100%\\); [1-9][0-9][0-9][0-9][0-9]+ values compared.*exit=0"
  ${golden}/warp_reduction/input --include ${golden}/common)
# Stateflow's copies of the reduction helpers (c5_workGroupReduction, every parameter and local
# spelled with the chart's prefix, the __shared__ partials inside the helper): 12 block sums.
gc2cl_verify_golden(warp_reduction_chart     4/4   1/1      2)
gc2cl_verify_test(golden:warp_primitives
  "run 1 \\(zeros, seed 1\\): not compared: gc2cl reference: integer division by zero in the export's host code.*run 3 \\(signed, seed 1\\): not compared: launched no kernel of the export.*1/1 entry points pass, 2/4 runs; kernels exercised 1/1 \\(100%\\); [1-9][0-9][0-9][0-9][0-9]+ values compared.*exit=0"
  ${golden}/warp_primitives/input --include ${golden}/common)
# With n < 0 (the signed run) the host allocates nothing and launches (2^32 + n + 63) / 64 blocks
# on those pointers: undefined on CUDA, and hours of fibers in the reference. The first three runs.
gc2cl_verify_golden(helper_address_spaces    2/3   1/1      5 --runs 3)
# cuBLAS, cuSOLVER and cuFFT calls: the reference runs loops, LAPACKE and FFTW on the host, the
# translation CLBlast, LAPACKE and clFFT on the device. FFTW and clFFT sum in different orders (up
# to 128 ulp): within twice the reference's own rounding error, the default accuracy mode.
# These exports have no kernel of their own: every value they compare comes from a library call.
gc2cl_verify_golden(library_calls            4/4   0/0      2)
gc2cl_verify_golden(library_solver           4/4   0/0      2)
gc2cl_verify_golden(library_fft              4/4   0/0      3)
# The rtol mode, kept as an option: FFTW and clFFT sum in different orders, measured up to 128 ulp,
# 5.3e-15 in --rtol's measure, so --rtol 1e-12 (about 190 times that) passes too.
gc2cl_verify_test(golden:library_fft:rtol "1/1 entry points pass, 4/4 runs.*exit=0"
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
gc2cl_verify_test(mutation:struct-field-index
  "run 0 \\(uniform, seed 1\\): FAIL.*s.peak\\[[0-9]\\]: reference .*exit=3"
  ${golden}/device_symbols/input --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/struct-field-index)
# Small damage in the default accuracy mode: one element never computed, and a constant moved by
# one part in 10^7 (far beyond double rounding, small beside the values). Both caught every run.
gc2cl_verify_test(mutation:loop-bound
  "lay run 0 \\(uniform, seed 1\\): FAIL.*y\\[63\\]: reference [-0-9.]+, translated 0; 1 of 64 differ.*lay run 3 \\(signed, seed 1\\): FAIL.*0/1 entry points pass, 0/4 runs.*exit=3"
  ${CMAKE_CURRENT_SOURCE_DIR}/layout_src_include --entry lay --budget 0 --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/loop-bound)
gc2cl_verify_test(mutation:constant-nudged
  "lay run 0 \\(uniform, seed 1\\): FAIL.*64 of 64 differ, max abs error 1e-07.*the reference's own rounding error there: up to [0-9.e-]+\\).*0/1 entry points pass, 0/4 runs.*exit=3"
  ${CMAKE_CURRENT_SOURCE_DIR}/layout_src_include --entry lay --budget 0 --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/constant-nudged)
gc2cl_verify_test(mutation:coder-array-dimension
  "colscale run 2 \\(edge, seed 1\\): FAIL.*s\\[0\\]: reference .*colscale run 3 \\(signed, seed 1\\): FAIL.*0/1 entry points pass.*exit=3"
  ${golden}/coder_gpu_array/input --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/coder-array-dimension)
gc2cl_verify_test(mutation:dropped-cast
  "run 0 \\(uniform, seed 1\\): FAIL.*b\\[[0-9]+\\]: reference 0, translated 1;.*written by nested_kernel1.*exit=3"
  ${golden}/nested_casts/input --include ${golden}/common
  --extra-rules ${CMAKE_CURRENT_SOURCE_DIR}/mutations/dropped-cast)

# Kernel coverage: every output agrees, but only the reference launches cov_kernel2, so every run
# fails, naming it. A crash names the executable and the kernel launched last.
gc2cl_verify_test(coverage-mismatch
  "cov run 0 \\(uniform, seed 1\\): FAIL: kernel coverage differs: the reference launched cov_kernel2, the translation did not.*0/1 entry points pass, 0/2 runs; kernels exercised 2/2 \\(100%\\); 64 values compared.*exit=3"
  ${CMAKE_CURRENT_SOURCE_DIR}/coverage_mismatch --include ${golden}/common --runs 2)
gc2cl_verify_test(crash-report
  "crash run 0 \\(uniform, seed 1\\): FAIL: the reference \\(crash.reference\\) crashed \\(signal 11, Segmentation fault\\); last kernel launched: crash_kernel1.*0/1 entry points pass, 0/1 runs.*exit=3"
  ${CMAKE_CURRENT_SOURCE_DIR}/crash_report --include ${golden}/common --runs 1)

# Layouts: sources in src/, headers in include/, two entry points (the example main calls both):
# both are verified by default, --entry picks one.
gc2cl_verify_test(layout-src-include
  "verify lay run 1 \\(zeros, seed 1\\): pass.*verify lay_scale run 1 \\(zeros, seed 1\\): pass.*2/2 entry points pass, 4/4 runs; kernels exercised 2/2 \\(100%\\); 192 values compared.*exit=0"
  ${CMAKE_CURRENT_SOURCE_DIR}/layout_src_include --include ${golden}/common --runs 2)
gc2cl_verify_test(layout-entry-option
  "verify lay_scale run 0 \\(uniform, seed 1\\): pass.*1/1 entry points pass, 1/1 runs; kernels exercised 1/2 \\(50%\\); 32 values compared.*exit=0"
  ${CMAKE_CURRENT_SOURCE_DIR}/layout_src_include --include ${golden}/common --runs 1 --entry lay_scale
  --budget 0)

# --sanitize: the export's own out-of-bounds read stops the reference under UBSan/ASan, which is
# reported as the export's (not compared), never as a translation bug; a clean export still passes.
gc2cl_verify_test(sanitize-export-ub
  "san run 0 \\(uniform, seed 1\\): not compared: the reference \\(san.reference\\) stopped at a sanitizer finding, in the export's own code \\([^)]*san.cpp:[0-9]+:[0-9]+: runtime error: index 16 out of bounds for type 'double \\[16\\]'\\); last kernel launched: san_kernel1.*exit=3"
  ${CMAKE_CURRENT_SOURCE_DIR}/sanitize_export_ub --include ${golden}/common --runs 1 --sanitize)
gc2cl_verify_test(sanitize-clean
  "1/1 entry points pass, 2/2 runs; kernels exercised 1/1 \\(100%\\); 148 values compared.*exit=0"
  ${golden}/nested_casts/input --include ${golden}/common --runs 2 --sanitize)

# The coverage search: gate_kernel2 runs only for inputs above 500, which no fixed run draws; the
# search finds such an input and keeps it as a compared run. Without a budget it stays unlaunched.
gc2cl_verify_test(coverage-search
  "gate run 4 \\(search: [^)]*\\): pass \\(1 outputs, 64 values\\); 2 kernels launched.*1/1 entry points pass, 5/5 runs; kernels exercised 2/2 \\(100%\\); 320 values compared.*exit=0"
  ${CMAKE_CURRENT_SOURCE_DIR}/coverage_search --include ${golden}/common)
gc2cl_verify_test(coverage-search-off
  "1/1 entry points pass, 4/4 runs; kernels exercised 1/2 \\(50%\\); 256 values compared.*exit=0"
  ${CMAKE_CURRENT_SOURCE_DIR}/coverage_search --include ${golden}/common --budget 0)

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
  "every entry point passes every run.*kernels exercised 1 / 1 &middot; 74 values compared.*<code>nested</code></td><td>pass</td><td>1 / 1")
