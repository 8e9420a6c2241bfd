#!/usr/bin/env bash
# Shapes of real exports that are not generated code: a MEX export split into src/ and include/
# whose rtwtypes.h takes its types from tmwtypes.h, a MathWorks runtime header helper_runtime
# replaces, a deep-learning runtime source and kernel file gc2cl does not map, a kernel defined in a
# header, and MATLAB headers (emlrt.h,
# mex.h) that host code needs. Every kernel is verified; what host code cannot be checked is said
# once, as a note; nothing of ours fails.
#   tests/cli/export_shapes_test.sh GC2CL SOURCE_ROOT
set -uo pipefail
gc2cl=$(realpath "${1:?usage: export_shapes_test.sh GC2CL SOURCE_ROOT}")
root=$(realpath "${2:?usage: export_shapes_test.sh GC2CL SOURCE_ROOT}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
cp -r "$root/tests/cli/data/mex_export" "$work/export"
cd "$work"

"$gc2cl" translate export -o out >got.out 2>got.err
rc=$?
[ $rc -eq 0 ] && pass "exit 0" || fail "exit $rc"
if grep -q 'GC2CL-W062' got.err; then
  echo "no OpenCL platform: skipped ($(head -1 got.err))"
  [ $failures -eq 0 ] && exit 77 || exit 1
fi
cat >want.err <<'X'
note[GC2CL-N063]: MATLAB (MEX target): host code needs emlrt.h from that SDK, which gc2cl does not provide; the TUs that include it were not compile-checked, the kernels were verified
include/clamp_kernel.cuh:4:8: warning[GC2CL-W302] rule leftover/global-qualifier: '__global__' left in include/clamp_kernel.cuh
  hint: no rule translated this; see rulesets/README.md, "Leftover scan"
src/MWCudaDimUtility.hpp: note[GC2CL-N065]: MathWorks runtime (launch utilities): src/MWCudaDimUtility.hpp replaced by helper_runtime's own, not emitted
src/MWFusedConvReLULayer.cpp: warning[GC2CL-W066]: MathWorks runtime (deep-learning runtime (cuDNN/TensorRT)): src/MWFusedConvReLULayer.cpp, src/MWFusedConvReLULayerImplKernel.cu is a library gc2cl does not map to OpenCL; copied unchanged, not translated
  hint: the generated code that calls it needs that library on the host
X
if cmp -s want.err got.err; then pass "stderr: one SDK note, the runtime files classified, no error"; else fail "stderr"; diff -u want.err got.err; fi
grep -q '4 kernels (2 translated, 2 unsupported); 0 errors, 2 warnings' got.out && pass "both kernels built, two reported" || { fail "summary"; cat got.out; }
[ -e out/src/MWCudaDimUtility.hpp ] && fail "the replaced runtime header was emitted" || pass "replaced runtime header not emitted"
cmp -s export/src/MWFusedConvReLULayer.cpp out/src/MWFusedConvReLULayer.cpp && pass "unmapped runtime source copied unchanged" || fail "unmapped runtime source"
grep -q 'target_include_directories(export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include' out/CMakeLists.txt \
  && pass "CMakeLists.txt has include/" || { fail "CMakeLists.txt include dirs"; grep include_directories out/CMakeLists.txt; }
grep -q 'src/MWFusedConvReLULayer.cpp' out/CMakeLists.txt && fail "the unmapped runtime source is in the library" || pass "unmapped runtime source not built"
# Nothing vanishes: the kernels of a header and of an unmapped runtime file are in the report too.
python3 - out/gc2cl-report.json <<'PY' && pass "report: both kernels translated, the other two accounted for" || fail "report"
import json, sys
r = json.load(open(sys.argv[1]))
got = sorted((k["name"], k["status"], k["file"], k["line"]) for k in r["kernels"])
assert got == [("clamp_kernel", "unsupported", "include/clamp_kernel.cuh", 4),
               ("fusedConvReLU", "unsupported", "src/MWFusedConvReLULayerImplKernel.cu", 3),
               ("gain_kernel1", "translated", "src/gain.cu", 15),
               ("scale_kernel1", "translated", "src/scale.cu", 15)], got
reasons = {k["name"]: k["reason"] for k in r["kernels"]}
assert "not from headers" in reasons["clamp_kernel"], reasons
assert "a library gc2cl does not map" in reasons["fusedConvReLU"], reasons
PY
# scale.cpp (no MATLAB header) was compiled against helper_runtime's tmwtypes.h: its failure would
# be an E061 in the exact stderr above. That the compile ran at all: CXX that always fails.
printf '#!/bin/sh\ncase "$*" in *--version*) exit 0;; esac\necho "x.cpp:1:1: error: forced" >&2; exit 1\n' >fail-cxx
chmod +x fail-cxx
CXX=$work/fail-cxx "$gc2cl" translate export -o out2 >/dev/null 2>got2.err
grep -q 'E061' got2.err && pass "host TUs are compile-checked by default" || { fail "no host compile ran"; cat got2.err; }
echo "$failures failure(s)"
[ $failures -eq 0 ]
