#!/usr/bin/env bash
# End-to-end tests of the gc2cl binary: exit codes, the input is never modified (checksummed before
# and after), no partial output on failure, out-dir refusals, --dry-run writes nothing, output is
# byte-identical across out-dir paths, --diff is accepted by patch and git apply.
#   tests/cli/cli_test.sh GC2CL SOURCE_ROOT
set -uo pipefail
gc2cl=$(realpath "${1:?usage: cli_test.sh GC2CL SOURCE_ROOT}")
root=$(realpath "${2:?usage: cli_test.sh GC2CL SOURCE_ROOT}")
data=$root/tests/cli/data
mini=$root/engine/rules/testdata/mini
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# expect_rc NAME RC COMMAND...: runs COMMAND, stdout/stderr to $work/last.{out,err}
expect_rc() {
  local name=$1 want=$2
  shift 2
  "$@" >"$work/last.out" 2>"$work/last.err"
  local rc=$?
  if [ "$rc" -eq "$want" ]; then pass "$name (exit $rc)"; else
    fail "$name: exit $rc, expected $want"; sed 's/^/  | /' "$work/last.err" | head -20; fi
}
checksum() { (cd "$1" && find . -print0 | sort -z | xargs -0 -I{} sh -c 'stat -c "%n %a %s" "{}"; [ -f "{}" ] && sha256sum "{}"' ) | sha256sum; }
no_temp_left() {  # no .NAME.gc2cl-tmp-* / -old-* folders beside $1
  local parent name
  parent=$(dirname "$1"); name=$(basename "$1")
  if compgen -G "$parent/.$name.gc2cl-*" >/dev/null; then fail "temporary folders left beside $1"; else pass "no temporary folder beside $1"; fi
}

cp -r "$data/small_export" "$work/export"
cp -r "$data/leftover_export" "$work/leftover"
before=$(checksum "$work/export")

# --- usage and version
expect_rc "--version" 0 "$gc2cl" --version
grep -q '^gc2cl [0-9]' "$work/last.out" || fail "--version prints 'gc2cl X.Y.Z'"
expect_rc "no arguments" 1 "$gc2cl"
expect_rc "unknown option" 1 "$gc2cl" translate "$work/export" -o "$work/o" --bogus
expect_rc "translate without -o" 1 "$gc2cl" translate "$work/export"
expect_rc "unknown command" 1 "$gc2cl" frobnicate

# --- a translation, from another working directory, with the built-in ruleset found unaided
(cd / && "$gc2cl" translate "$work/export" -o "$work/out1" --diff "$work/d1.diff" \
   --report "$work/r1.json" >"$work/last.out" 2>"$work/last.err")
rc=$?
[ $rc -eq 0 ] && pass "translate (exit 0)" || { fail "translate: exit $rc"; cat "$work/last.err"; }
for f in small.cpp small.cl small.h rtwtypes.h README.txt examples/main.cpp gc2cl-report.json; do
  [ -f "$work/out1/$f" ] || fail "OUT lacks $f"
done
cmp -s "$work/out1/README.txt" "$data/small_export/README.txt" || fail "other files are copied unchanged"
cmp -s "$work/r1.json" "$work/out1/gc2cl-report.json" && pass "--report copy equals OUT's report" || fail "--report differs"
python3 - "$work/out1/gc2cl-report.json" <<'PY' && pass "report JSON shape" || fail "report JSON shape"
import json, sys
r = json.load(open(sys.argv[1]))
for k in ["gc2cl_version", "ruleset", "target", "files", "kernels", "diagnostics", "rules",
          "rules_never_fired", "provenance", "summary"]:
    assert k in r, k
assert r["ruleset"] == "gpucoder" and r["target"] == "pocl-cpu"
k = r["kernels"][0]
assert k["cuda_name"] == "small_kernel1" and k["file"] == "small.cu" and k["status"] == "translated", k
assert set(r["rules_never_fired"]) == {i for i, n in r["rules"].items() if n == 0}
assert any(p["rule"] for p in r["provenance"]["small.cl"])
assert "/" not in r["export_name"]
PY
grep -q "$work" "$work/out1/gc2cl-report.json" && fail "report holds an absolute path"
[ "$(checksum "$work/export")" = "$before" ] && pass "input untouched" || fail "input changed"

# --- the diff: patch and git apply accept it, and it reproduces every emitted file
cp -r "$data/small_export" "$work/patched"
(cd "$work/patched" && git apply --stat "$work/d1.diff" >/dev/null 2>&1) && pass "git apply --stat accepts --diff" || fail "git apply --stat rejects --diff"
(cd "$work/patched" && patch -p1 --dry-run <"$work/d1.diff" >/dev/null 2>&1) && pass "patch --dry-run accepts --diff" || fail "patch --dry-run rejects --diff"
python3 - "$work/d1.diff" "$data/small_export" "$work/out1" "$work" <<'PY' && pass "diff reproduces the outputs" || fail "diff does not reproduce the outputs"
import re, subprocess, sys
diff, src, out, work = sys.argv[1:]
parts = [p for p in re.split(r'(?m)^(?=--- a/)', open(diff).read()) if p.strip()]
assert parts
for p in parts:
    old = re.match(r'--- a/(\S+)', p).group(1)
    new = re.search(r'(?m)^\+\+\+ b/(\S+)', p).group(1)
    open(work + "/one.diff", "w").write(p)
    subprocess.run(["patch", "-s", "-o", work + "/one.out", src + "/" + old, work + "/one.diff"], check=True)
    assert open(work + "/one.out", "rb").read() == open(out + "/" + new, "rb").read(), new
PY

# --- determinism: another out-dir path, another working directory
mkdir -p "$work/elsewhere/deeper"
(cd "$work/elsewhere" && "$gc2cl" translate "$work/export" -o deeper/out2 >/dev/null 2>&1)
diff -r "$work/out1" "$work/elsewhere/deeper/out2" >/dev/null && pass "byte-identical across out-dir paths" || fail "output depends on the out-dir path"

# --- re-translating into an OUT made by gc2cl replaces it
echo stale >"$work/out1/stale.txt"
expect_rc "re-translate into gc2cl's OUT" 0 "$gc2cl" translate "$work/export" -o "$work/out1"
[ -e "$work/out1/stale.txt" ] && fail "old OUT content survived the replacement"
no_temp_left "$work/out1"

# --- --dry-run writes nothing
expect_rc "--dry-run" 0 "$gc2cl" translate "$work/export" -o "$work/dry" --dry-run --diff "$work/dry.diff"
[ -e "$work/dry" ] || [ -e "$work/dry.diff" ] && fail "--dry-run wrote something" || pass "--dry-run wrote nothing"

# --- out-dir refusals: exit 2, nothing created
expect_rc "OUT equal to EXPORT" 2 "$gc2cl" translate "$work/export" -o "$work/export/."
grep -q 'error\[GC2CL-E021\]' "$work/last.err" || fail "OUT = EXPORT names E021"
expect_rc "OUT inside EXPORT" 2 "$gc2cl" translate "$work/export" -o "$work/export/sub/out"
[ -e "$work/export/sub" ] && fail "a refused OUT inside EXPORT was created"
expect_rc "EXPORT inside OUT" 2 "$gc2cl" translate "$work/export" -o "$work" --force
echo file >"$work/afile"
expect_rc "OUT is an existing file" 2 "$gc2cl" translate "$work/export" -o "$work/afile"
mkdir -p "$work/mine" && echo precious >"$work/mine/notes.txt"
expect_rc "OUT not made by gc2cl" 2 "$gc2cl" translate "$work/export" -o "$work/mine"
[ "$(cat "$work/mine/notes.txt")" = precious ] || fail "a refused OUT was touched"
expect_rc "OUT not made by gc2cl, --force" 0 "$gc2cl" translate "$work/export" -o "$work/mine" --force
expect_rc "--report inside EXPORT" 2 "$gc2cl" translate "$work/export" -o "$work/o6" --report "$work/export/r.json"
expect_rc "--diff inside EXPORT" 2 "$gc2cl" translate "$work/export" -o "$work/o6" --diff "$work/export/d.diff"
[ -e "$work/export/r.json" ] || [ -e "$work/export/d.diff" ] || [ -e "$work/o6" ] && fail "a refused side file or OUT was written"
expect_rc "own output as input" 2 "$gc2cl" translate "$work/out1" -o "$work/again"
grep -q 'error\[GC2CL-E023\]' "$work/last.err" || fail "own output names E023"
[ -e "$work/again" ] && fail "refusing own output created OUT"

# --- no partial output on a write failure: fresh OUT, and an existing OUT kept intact
GC2CL_FAULT_WRITE_AFTER=2 expect_rc "write failure midway" 4 "$gc2cl" translate "$work/export" -o "$work/broken"
[ -e "$work/broken" ] && fail "a failed write left OUT behind" || pass "a failed write left no OUT"
no_temp_left "$work/broken"
keep=$(checksum "$work/out1")
GC2CL_FAULT_WRITE_AFTER=1 expect_rc "write failure over an existing OUT" 4 "$gc2cl" translate "$work/export" -o "$work/out1"
[ "$(checksum "$work/out1")" = "$keep" ] && pass "the previous OUT is intact" || fail "the previous OUT was damaged"
no_temp_left "$work/out1"

# --- invalid ruleset / target: exit 2 before any input is read, nothing written
mkdir -p "$work/badrules" && printf 'rules:\n  - id: x/y\n    bogus: 1\n' >"$work/badrules/bad.yaml"
expect_rc "invalid extra rules" 2 "$gc2cl" translate "$work/export" -o "$work/o3" --extra-rules "$work/badrules"
grep -q "bad.yaml:3:5: error\[GC2CL-E003\] rule x/y: unknown key 'bogus'" "$work/last.err" || fail "ruleset error is located"
[ -e "$work/o3" ] && fail "an invalid ruleset still wrote OUT"
expect_rc "unknown target" 2 "$gc2cl" translate "$work/export" -o "$work/o4" --target no-such-target
expect_rc "missing export" 2 "$gc2cl" translate "$work/nope" -o "$work/o5"

# --- --strict: leftovers give exit 3, and the output is still written
expect_rc "leftovers without --strict" 0 "$gc2cl" translate "$work/leftover" -o "$work/lo1" --ruleset "$mini"
grep -q 'warp.cu:3:12: warning\[GC2CL-W301\] rule leftover/warpSize' "$work/last.err" || fail "leftover located in the .cu"
expect_rc "leftovers with --strict" 3 "$gc2cl" translate "$work/leftover" -o "$work/lo2" --ruleset "$mini" --strict
[ -f "$work/lo2/warp.cl" ] || fail "--strict still writes the output"

# --- scan writes nothing; rules list/lint/test
expect_rc "scan" 0 "$gc2cl" scan "$work/export"
grep -q '^cuda_tu	small.cu' "$work/last.out" || fail "scan lists the inventory"
# scan builds nothing: its kernels are unverified
grep -q 'kernel	small.cu:11	small_kernel1	unverified' "$work/last.out" || fail "scan lists kernels"
expect_rc "scan --strict with leftovers" 3 "$gc2cl" scan "$work/leftover" --ruleset "$mini" --strict
expect_rc "rules list" 0 "$gc2cl" rules list --ruleset "$mini"
grep -q '^builtins/thread-idx	builtins	device	supported' "$work/last.out" || fail "rules list columns"
expect_rc "rules lint" 0 "$gc2cl" rules lint --ruleset "$mini"
expect_rc "rules test" 0 "$gc2cl" rules test --ruleset "$mini"
grep -q '16 examples ran, 0 failed' "$work/last.out" || fail "rules test counts examples"
expect_rc "rules test with zero examples" 2 "$gc2cl" rules test --ruleset "$root/engine/rules/testdata/no-examples"
expect_rc "rules lint on a broken folder" 2 "$gc2cl" rules lint --ruleset "$mini" --extra-rules "$work/badrules"

[ "$(checksum "$work/export")" = "$before" ] && pass "input untouched after every run" || fail "input changed"
echo "cli_test: $failures failure(s)"
[ "$failures" -eq 0 ]
