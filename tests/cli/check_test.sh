#!/usr/bin/env bash
# `gc2cl translate --check`: every emitted .cl is built on an OpenCL device and every .cpp compiled
# with the system compiler; errors come back at the ORIGINAL .cu lines (GC2CL-E060/E061), a kernel
# whose .cl does not build is reported unsupported (never translated), exit 3; no OpenCL platform
# is a warning (GC2CL-W062), not an error. Compares stderr/stdout exactly.
#   tests/cli/check_test.sh GC2CL SOURCE_ROOT
set -uo pipefail
gc2cl=$(realpath "${1:?usage: check_test.sh GC2CL SOURCE_ROOT}")
root=$(realpath "${2:?usage: check_test.sh GC2CL SOURCE_ROOT}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
same() {  # NAME WANT_FILE GOT_FILE
  if cmp -s "$2" "$3"; then pass "$1"; else fail "$1"; diff -u "$2" "$3" | head -30; fi
}
command -v c++ >/dev/null || { echo "no c++: skipped"; exit 77; }
cp -r "$root/tests/cli/data/check_export" "$work/export"
cd "$work"
export GC2CL_CACHE_DIR=$work/cache  # a verification cache of this test's own, empty at first

# --- --check and no OpenCL platform: an error (exit 3); the host half still runs
OCL_ICD_VENDORS=$work/no-vendors "$gc2cl" translate export -o out0 --check >got0.out 2>got0.err
rc=$?
[ $rc -eq 3 ] && pass "--check, no platform: exit 3" || fail "--check, no platform: exit $rc"
cat >want0.err <<'X'
error[GC2CL-E064]: --check: no OpenCL platform: the .cl files were not built, kernels are unverified
scale.cu:48:3: error[GC2CL-E061]: C++ compile fails at scale.cpp:33: 'undeclared_host_counter' was not declared in this scope
X
same "--check, no platform: stderr" want0.err got0.err
grep -q 'no OpenCL platform: nothing could be verified' got0.out && pass "--check, no platform: stdout says so" || fail "--check, no platform: stdout"

# --- default, no OpenCL platform: one warning, kernels "unverified", exit 0
OCL_ICD_VENDORS=$work/no-vendors "$gc2cl" translate export -o out0b >got0b.out 2>got0b.err
rc=$?
[ $rc -eq 0 ] && pass "default, no platform: exit 0" || fail "default, no platform: exit $rc"
grep -q '^warning\[GC2CL-W062\]: verification: no OpenCL platform: the .cl files were not built, kernels are unverified$' got0b.err \
  && pass "default, no platform: one warning" || { fail "default, no platform: warning"; cat got0b.err; }
grep -q '(0 translated, 2 unverified (no OpenCL platform), 0 unsupported)' got0b.out \
  && pass "default, no platform: summary says unverified" || { fail "default, no platform: summary"; cat got0b.out; }

# --- --no-check: nothing is built, nothing is claimed
"$gc2cl" translate export -o out1 --no-check >got1.out 2>got1.err
[ $? -eq 0 ] && pass "--no-check: exit 0" || fail "--no-check: exit"
[ -s got1.err ] && fail "--no-check: no diagnostics expected" || pass "--no-check: quiet"
grep -q '(0 translated, 2 unverified (--no-check), 0 unsupported)' got1.out \
  && pass "--no-check: summary says unverified" || { fail "--no-check: summary"; cat got1.out; }
python3 - out1/gc2cl-report.json <<'PY' && pass "--no-check: report statuses unverified" || fail "--no-check: report"
import json, sys
r = json.load(open(sys.argv[1]))
assert [k["status"] for k in r["kernels"]] == ["unverified", "unverified"], r["kernels"]
assert r["summary"]["kernels_unverified"] == 2
PY

# --- with a device
GC2CL_VERIFY_CACHE=0 "$gc2cl" translate export -o probe --check >/dev/null 2>probe.err  # leaves the cache empty
if grep -q 'GC2CL-E064' probe.err; then
  echo "no OpenCL device: the device half is skipped ($(head -1 probe.err))"
  [ $failures -eq 0 ] && exit 77 || exit 1
fi
"$gc2cl" translate export -o out2 --check >got2.out 2>got2.err
rc=$?
[ $rc -eq 3 ] && pass "--check with build errors: exit 3" || fail "--check: exit $rc"
cat >want2.err <<'X'
scale.cu:34:12: error[GC2CL-E060]: OpenCL build fails at scale.cl:22: use of undeclared identifier 'not_an_opencl_function'
  hint: reported unsupported (the build fails with them): scale_kernel2
scale.cu:46:3: warning[GC2CL-W208] rule generator/launch: launch of kernel 'scale_kernel2', which is not translated: the OpenCL build fails: scale.cl:22:12: error: use of undeclared identifier 'not_an_opencl_function'
  hint: the call is kept as a stub; at run time it sets cudaErrorInvalidDeviceFunction (cudaGetLastError)
scale.cu:48:3: error[GC2CL-E061]: C++ compile fails at scale.cpp:33: 'undeclared_host_counter' was not declared in this scope
X
same "--check: stderr" want2.err got2.err
cat >want2.out <<X
gc2cl: translated 1 translation unit, 2 kernels (1 translated, 1 unsupported); 2 errors, 1 warning
gc2cl: wrote 5 files to out2 (report: gc2cl-report.json)
gc2cl: --check: 2 build errors in the emitted code
X
# How long verifying took: one line (1 whole-file build, 1 after the cut), then the same stdout.
grep -q '^gc2cl: verification took: 2 OpenCL builds [0-9.]* s, 1 C++ compile [0-9.]* s$' got2.out \
  && pass "--check: stdout says how long verifying took" || { fail "--check: verification time"; cat got2.out; }
sed -i '/^gc2cl: verification took: /d' got2.out
same "--check: stdout" want2.out got2.out
python3 - out2/gc2cl-report.json <<'PY' && pass "report: kernel2 unsupported with the build error" || fail "report"
import json, sys
r = json.load(open(sys.argv[1]))
k = {x["name"]: x for x in r["kernels"]}
assert k["scale_kernel1"]["status"] == "translated", k
assert k["scale_kernel2"]["status"] == "unsupported", k
assert k["scale_kernel2"]["reason"] == ("the OpenCL build fails: scale.cl:22:12: error: use of "
                                        "undeclared identifier 'not_an_opencl_function'"), k
assert k["scale_kernel2"]["cl_file"] == ""
assert r["summary"]["kernels_unsupported"] == 1
v = r["verification"]
assert (v["cl_builds"], v["cpp_compiles"]) == (2, 1), v
codes = [(d["code"], d["file"], d["line"]) for d in r["diagnostics"]]
assert codes == [("GC2CL-E060", "scale.cu", 34), ("GC2CL-W208", "scale.cu", 46),
                 ("GC2CL-E061", "scale.cu", 48)], codes
PY
grep -q 'scale_kernel2 is not translated' out2/scale.cl && pass "the failing kernel is cut from scale.cl" || fail "scale.cl still defines scale_kernel2"
grep -q 'not_an_opencl_function' out2/scale.cl && fail "scale.cl keeps the failing call" || true
grep -q '/\* gc2cl: kernel scale_kernel2 is not translated (see the report) \*/' out2/scale.cpp &&
  pass "its launch in scale.cpp is a stub" || fail "scale.cpp still launches scale_kernel2 with its arguments"
# Deterministic: a second run gives the same bytes (no temporary file names in the report).
"$gc2cl" translate export -o out3 --check >got3.out 2>got3.err
diff -r out2 out3 >/dev/null && pass "--check output is deterministic" || fail "--check output differs between runs"
# That second run took every result from the verification cache, said so, and reported the same.
grep -q '^gc2cl: verification took: 2 OpenCL builds .*, 1 C++ compile .* (3 of them from the verification cache)$' got3.out \
  && pass "second run: results from the verification cache, said in the summary" || { fail "second run: cache"; cat got3.out; }
same "second run: stderr as the first" got2.err got3.err
GC2CL_VERIFY_CACHE=0 "$gc2cl" translate export -o out4 --check >got4.out 2>got4.err
grep -q 'verification cache' got4.out && fail "GC2CL_VERIFY_CACHE=0 still used the cache" || pass "GC2CL_VERIFY_CACHE=0: every build ran"
diff -r out2 out4 >/dev/null && pass "GC2CL_VERIFY_CACHE=0: same output" || fail "GC2CL_VERIFY_CACHE=0: output differs"

# --- the default verifies as --check does, but build errors do not fail the run
"$gc2cl" translate export -o out5 >got5.out 2>got5.err
rc=$?
[ $rc -eq 0 ] && pass "default with build errors: exit 0" || fail "default: exit $rc"
same "default: stderr as with --check" want2.err got5.err
sed -i '/^gc2cl: verification took: /d' got5.out
sed -e 's/out2/out5/' -e 's/--check: 2 build errors/verification: 2 build errors/' want2.out >want5.out
same "default: stdout" want5.out got5.out
diff -r -x gc2cl-report.json out2 out5 >/dev/null && pass "default: same files as --check" || fail "default: files differ from --check"

# --- a clean export builds: exit 0, no diagnostics
"$gc2cl" translate "$root/frenet_case/gpucoder_export" -o out4 --check >got4.out 2>got4.err
rc=$?
[ $rc -eq 0 ] && pass "frenet export: --check exit 0" || { fail "frenet export: --check exit $rc"; cat got4.err; }
[ -s got4.err ] && { fail "frenet export: --check printed diagnostics"; cat got4.err; } || pass "frenet export: nothing printed on stderr"

echo "$failures failure(s)"
[ $failures -eq 0 ]
