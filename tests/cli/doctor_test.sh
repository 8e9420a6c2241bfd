#!/usr/bin/env bash
# gc2cl doctor (text and --json) on this machine's OpenCL, --device SELECTOR for translate's build
# check and for verify (a match runs there; no match is exit 2 listing the devices), and the
# progress line (shown with --progress into a file, absent by default in a pipe). Without an OpenCL
# platform doctor must say so and exit 0; the rest then skips (77; a failure under
# GC2CL_REQUIRE_DEVICE=1).
#   tests/cli/doctor_test.sh GC2CL SOURCE_ROOT
set -uo pipefail
gc2cl=$(realpath "${1:?usage: doctor_test.sh GC2CL SOURCE_ROOT}")
root=$(realpath "${2:?usage: doctor_test.sh GC2CL SOURCE_ROOT}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export GC2CL_CACHE_DIR=$work/cache   # builds really run, and doctor shows this folder
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

"$gc2cl" doctor >"$work/doctor.txt" 2>"$work/doctor.err"; rc=$?
[ $rc -eq 0 ] && pass "doctor: exit 0" || fail "doctor: exit $rc: $(head -3 "$work/doctor.err")"
"$gc2cl" doctor --json >"$work/doctor.json" 2>"$work/doctor.err"; rc=$?
[ $rc -eq 0 ] && pass "doctor --json: exit 0" || fail "doctor --json: exit $rc"
python3 - "$work/doctor.json" "$work/cache" >"$work/first-device" <<'PY' || fail "doctor --json content"
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("gc2cl_version", "opencl", "host_compiler", "libraries", "cache"):
    assert k in d, k
assert d["cache"]["dir"] == sys.argv[2], d["cache"]
assert [a["name"] for a in d["cache"]["areas"]][-1] == "verify"
assert {l["name"] for l in d["libraries"]} == {"CLBlast", "clFFT", "LAPACKE", "FFTW"}
assert d["host_compiler"]["found"], d["host_compiler"]
devices = [(p, x) for p in d["opencl"]["platforms"] for x in p["devices"]]
for p, x in devices:
    for ext in ("cl_khr_fp64", "cl_khr_fp16", "cl_khr_subgroups", "cl_khr_int64_base_atomics",
                "cl_khr_int64_extended_atomics"):
        assert isinstance(x["extensions"][ext], bool), ext
        assert x["extensions"][ext] == (ext in x["all_extensions"]), ext
    assert x["version"].startswith("OpenCL"), x["version"]
    for t in x["target_profiles"]:
        assert t not in x["target_profiles_not_satisfied"], t
pocl = [x for p, x in devices if "Portable Computing Language" in p["name"] and x["type"] == "cpu"]
if pocl:  # PoCL's CPU device has doubles: it satisfies pocl-cpu
    assert pocl[0]["extensions"]["cl_khr_fp64"], pocl[0]
    assert "pocl-cpu" in pocl[0]["target_profiles"], pocl[0]
print(devices[0][1]["name"] if devices else "")
PY
device=$(cat "$work/first-device")
if [ -z "$device" ]; then
  grep -q "^OpenCL: no OpenCL" "$work/doctor.txt" && pass "doctor says there is no OpenCL device" ||
    fail "no device in the JSON, and the text does not say so"
  [ "$failures" -gt 0 ] && exit 1
  echo "SKIP: no OpenCL device: --device and the build progress are not tested"; exit 77
fi
pass "doctor --json names the device '$device'"
grep -qF "device 0: $device" "$work/doctor.txt" && grep -q "target profiles: .*pocl-cpu" "$work/doctor.txt" &&
  grep -q "fp64 yes" "$work/doctor.txt" && grep -q "^cache: $work/cache" "$work/doctor.txt" &&
  pass "doctor's text names the device, its fp64 and profiles, the cache" || { fail "doctor's text"; cat "$work/doctor.txt"; }

# --device: a case-changed substring of the device name matches; nonsense does not.
exp=$root/tests/cli/data/small_export
golden=$root/tests/golden/shared_barrier/input
selector=$(echo "${device:0:6}" | tr '[:lower:][:upper:]' '[:upper:][:lower:]')
"$gc2cl" translate "$exp" -o "$work/match" --device "$selector" --check >"$work/m.out" 2>"$work/m.err"; rc=$?
[ $rc -eq 0 ] && grep -q "OpenCL build" "$work/m.out" && pass "translate --device '$selector' builds there" ||
  { fail "translate --device '$selector': exit $rc"; cat "$work/m.err" "$work/m.out"; }
"$gc2cl" translate "$exp" -o "$work/nomatch" --device no-such-device-xyz >"$work/n.out" 2>"$work/n.err"; rc=$?
[ $rc -eq 2 ] && grep -q "GC2CL-E067" "$work/n.err" && grep -q "no-such-device-xyz" "$work/n.err" &&
  grep -qF "device 0 '$device'" "$work/n.err" && pass "an unmatched --device is exit 2 listing the devices" ||
  { fail "translate --device no-such-device-xyz: exit $rc"; cat "$work/n.err"; }
[ ! -e "$work/nomatch" ] && pass "an unmatched --device writes nothing" || fail "an unmatched --device wrote $work/nomatch"
"$gc2cl" verify "$golden" --include "$root/tests/golden/common" --device no-such-device-xyz --report "$work/v.json" >/dev/null 2>"$work/vn.err"; rc=$?
[ $rc -eq 2 ] && grep -q "GC2CL-E067" "$work/vn.err" && pass "verify with an unmatched --device: exit 2" ||
  { fail "verify --device no-such-device-xyz: exit $rc"; cat "$work/vn.err"; }

# Progress: with --progress into a file, the files and the builds (and verify's runs) are shown;
# by default, into a pipe, nothing.
"$gc2cl" translate "$exp" -o "$work/p1" --progress >/dev/null 2>"$work/p1.err"; rc=$?
[ $rc -eq 0 ] && grep -q "^gc2cl: translating [0-9]*/[0-9]* files" "$work/p1.err" &&
  grep -q "[0-9]/[0-9]* builds" "$work/p1.err" && pass "--progress into a file shows files and builds" ||
  { fail "--progress: exit $rc"; cat "$work/p1.err"; }
last=$(grep "builds" "$work/p1.err" | tail -1 | sed 's/.*, \([0-9]*\)\/\([0-9]*\) builds/\1 \2/')
read -r done total <<< "$last"
[ -n "$done" ] && [ "$done" = "$total" ] && pass "the last progress line has every build done ($last)" ||
  fail "the last progress line: '$last'"
grep -q $'\r' "$work/p1.err" && fail "progress into a file holds carriage returns" || pass "progress into a file: plain lines"
"$gc2cl" translate "$exp" -o "$work/p2" 2>&1 | cat >"$work/p2.all"
grep -q "translating" "$work/p2.all" && fail "progress shown in a pipe without --progress" || pass "no progress in a pipe by default"
"$gc2cl" verify "$golden" --include "$root/tests/golden/common" --device "$selector" --runs 2 --budget 0 -o "$work/vw" --report "$work/v.json" \
  --progress >"$work/v.out" 2>"$work/v.err"; rc=$?
[ $rc -eq 0 ] && grep -q "^gc2cl: verify .*: run 2/2" "$work/v.err" && grep -q "^gc2cl: translating" "$work/v.err" &&
  pass "verify --device --progress: passes, shows the translation and each run" ||
  { fail "verify --device '$selector' --progress: exit $rc"; cat "$work/v.err" "$work/v.out" | head -30; }

if [ "$failures" -gt 0 ]; then echo "doctor_test: $failures failure(s)"; exit 1; fi
echo "PASS doctor_test"
