#!/usr/bin/env bash
# `gc2cl rules explain ID`, `gc2cl rules new AREA/NAME` and `gc2cl rules lint`: exact outputs.
#   tests/cli/rules_tools_test.sh GC2CL SOURCE_ROOT
set -uo pipefail
gc2cl=$(realpath "${1:?usage: rules_tools_test.sh GC2CL SOURCE_ROOT}")
root=$(realpath "${2:?usage: rules_tools_test.sh GC2CL SOURCE_ROOT}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# run NAME RC COMMAND...: runs COMMAND in $work, checks the exit code, keeps got.out / got.err
run() {
  local name=$1 want=$2
  shift 2
  (cd "$work" && "$@" >got.out 2>got.err)
  local rc=$?
  [ $rc -eq "$want" ] && pass "$name (exit $rc)" || { fail "$name: exit $rc, expected $want"; cat "$work/got.err"; }
}
same() {  # NAME WANT_FILE GOT_FILE
  if cmp -s "$2" "$3"; then pass "$1"; else fail "$1"; diff -u "$2" "$3" | head -30; fi
}
cp -r "$root/engine/rules/testdata/mini" "$work/mini"
cp -r "$root/tests/cli/data/small_export" "$work/export"

# --- rules explain
run "explain a rewrite rule" 0 "$gc2cl" rules explain builtins/thread-idx --ruleset mini
cat >"$work/want.out" <<'X'
rule builtins/thread-idx
  file:        mini/rules/builtins/thread-idx.yaml:2
  phase:       builtins (2 of 5)
  scope:       device
  status:      supported
  inside:      any
  sees:        code
  description: threadIdx.x/y/z -> get_local_id(0/1/2)
  pattern:     \bthreadIdx\.${axis}\b
  holes:       axis (ident)
  replace:     get_local_id(${axis|dim})
  map dim: x->0 y->1 z->2
  examples (1):
    "int i = threadIdx.x + threadIdx.y;"
      -> "int i = get_local_id(0) + get_local_id(1);"
  untouched (3):
    "// threadIdx.x in a comment"
    "printf(\"threadIdx.x\");"
    "int mythreadIdx_x;"
  hits:        see "rules" in a gc2cl-report.json (or: rules explain builtins/thread-idx --report OUT/gc2cl-report.json)
X
same "explain: stdout" "$work/want.out" "$work/got.out"

run "explain a report-only rule" 0 "$gc2cl" rules explain report/cublas --ruleset mini
cat >"$work/want.out" <<'X'
rule report/cublas
  file:        mini/rules/host/memcpy.yaml:18
  phase:       report (5 of 5)
  scope:       host
  status:      unsupported
  inside:      any
  sees:        code
  description: cuBLAS calls are not translated
  pattern:     \bcublas[A-Z]\w*\s*\(
  report-only: warning GC2CL-W210: cuBLAS call is not translated
  hint:        keep this function on the CPU or link an OpenCL BLAS
  examples (1):
    "cublasSgemm(h, a);"
      -> "cublasSgemm(h, a);"
  untouched (1):
    "// cublasSgemm(h, a);"
  hits:        see "rules" in a gc2cl-report.json (or: rules explain report/cublas --report OUT/gc2cl-report.json)
X
same "explain report-only: stdout" "$work/want.out" "$work/got.out"

run "explain a leftover check" 0 "$gc2cl" rules explain leftover/launch --ruleset mini
cat >"$work/want.out" <<'X'
rule leftover/launch (leftover check: runs after the last phase)
  scope:    all
  reports:  warning GC2CL-W301 (device) / GC2CL-W302 (host): kernel launch '<<<' left
  hint:     no rule translated this; see rulesets/README.md, "Leftover scan"
X
same "explain leftover: stdout" "$work/want.out" "$work/got.out"

(cd "$work" && "$gc2cl" translate export -o out --ruleset mini >/dev/null 2>&1)
run "explain with a report" 0 "$gc2cl" rules explain builtins/thread-idx --ruleset mini --report out/gc2cl-report.json
n=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["rules"]["builtins/thread-idx"])' "$work/out/gc2cl-report.json")
echo "  hits:        $n in out/gc2cl-report.json" >"$work/want.out"
tail -1 "$work/got.out" >"$work/got.last"
same "explain --report: hit count" "$work/want.out" "$work/got.last"

run "explain an unknown id" 2 "$gc2cl" rules explain no/such-rule --ruleset mini
printf '%s\n' "error[GC2CL-E005]: no rule 'no/such-rule' in ruleset mini" \
  '  hint: `gc2cl rules list` shows the ids' >"$work/want.err"
same "explain unknown: stderr" "$work/want.err" "$work/got.err"
run "explain without an id" 1 "$gc2cl" rules explain --ruleset mini

# --- rules new
run "new into an extra folder" 0 "$gc2cl" rules new math/fast-exp --ruleset mini --extra-rules mine
echo "gc2cl rules new: wrote mine/math/fast-exp.yaml (rule math/fast-exp, phase includes, scope all)" >"$work/want.out"
same "new: stdout" "$work/want.out" "$work/got.out"
cat >"$work/want.yaml" <<'X'
# math/fast-exp: scaffolded by `gc2cl rules new`. Edit the pattern, replace, examples and
# untouched cases, then run `gc2cl rules test` (rulesets/README.md describes every key).
rules:
  - id: math/fast-exp
    phase: includes
    scope: all
    status: partial
    description: 'old_fast_exp(x) -> new_fast_exp(x) (describe the construct)'
    note: 'what it does not cover, and why the rewrite is correct'
    pattern: '\bold_fast_exp\s*\(${x:arg}\)'
    replace: 'new_fast_exp(${x})'
    examples:
      - input: 'y = old_fast_exp(a + b[1]);'
        expect: 'y = new_fast_exp(a + b[1]);'
    untouched:
      - '// old_fast_exp(a) in a comment'
      - 'printf("old_fast_exp(a)");'
      - 'y = my_old_fast_exp(a);'
X
same "new: the scaffolded file" "$work/want.yaml" "$work/mine/math/fast-exp.yaml"
# ... and validates against rulesets/schema.json (what editors use), where jsonschema is installed.
if python3 -c 'import jsonschema, yaml' 2>/dev/null; then
  python3 - "$root/rulesets/schema.json" "$work/mine/math/fast-exp.yaml" <<'PY' && pass "the scaffold validates against schema.json" || fail "the scaffold does not validate against schema.json"
import json, sys, jsonschema, yaml
jsonschema.validate(yaml.safe_load(open(sys.argv[2])), json.load(open(sys.argv[1])))
PY
fi
run "the scaffold passes rules test" 0 "$gc2cl" rules test --ruleset mini --extra-rules mine
grep -q ' 0 failed' "$work/got.out" && pass "rules test: 0 failed" || fail "rules test: $(cat "$work/got.out")"
run "the scaffold passes rules lint" 0 "$gc2cl" rules lint --ruleset mini --extra-rules mine
run "the scaffold is explained" 0 "$gc2cl" rules explain math/fast-exp --ruleset mini --extra-rules mine
sed -n 2p "$work/got.out" >"$work/got.line"
echo "  file:        mine/math/fast-exp.yaml:4" >"$work/want.line"
same "explain the scaffold: file line" "$work/want.line" "$work/got.line"
# The scaffold translates what its example says.
mkdir -p "$work/fx"
printf '#include "rtwtypes.h"\nvoid f(double a) { double y = old_fast_exp(a); (void)y; }\n' >"$work/fx/f.cu"
(cd "$work" && "$gc2cl" translate fx -o fxo --ruleset mini --extra-rules mine >/dev/null 2>&1)
grep -q 'new_fast_exp(a)' "$work/fxo/f.cpp" && pass "the scaffold rule fires in translate" || fail "the scaffold rule did not fire"

sum_before=$(sha256sum "$work/mine/math/fast-exp.yaml")
run "new refuses an existing id" 2 "$gc2cl" rules new math/fast-exp --ruleset mini --extra-rules mine
echo "mine/math/fast-exp.yaml:4: error[GC2CL-E007]: rule 'math/fast-exp' exists already" >"$work/want.err"
same "new existing id: stderr" "$work/want.err" "$work/got.err"
run "new refuses an id of the ruleset" 2 "$gc2cl" rules new builtins/thread-idx --ruleset mini --extra-rules mine
echo "mini/rules/builtins/thread-idx.yaml:2: error[GC2CL-E007]: rule 'builtins/thread-idx' exists already" >"$work/want.err"
same "new ruleset id: stderr" "$work/want.err" "$work/got.err"
[ "$(sha256sum "$work/mine/math/fast-exp.yaml")" = "$sum_before" ] && pass "nothing overwritten" || fail "fast-exp.yaml changed"
# An existing file of that name (with another id inside) is never overwritten.
mkdir -p "$work/mine2/demo"
printf 'rules: []\n' >"$work/mine2/demo/taken.yaml"
run "new refuses an existing file" 2 "$gc2cl" rules new demo/taken --ruleset mini --extra-rules mine2
echo "mine2/demo/taken.yaml: error[GC2CL-E021]: exists already: rules new never overwrites" >"$work/want.err"
same "new existing file: stderr" "$work/want.err" "$work/got.err"
grep -qx 'rules: \[\]' "$work/mine2/demo/taken.yaml" && pass "existing file untouched" || fail "existing file changed"
for bad in ../escape/x /abs/x math/../x Math/Upper noslash math/x.yaml; do
  run "new refuses '$bad'" 1 "$gc2cl" rules new "$bad" --ruleset mini --extra-rules mine
  printf '%s\n' "error[GC2CL-E005]: '$bad' is not a rule id AREA/NAME" \
    "  hint: kebab-case parts of [a-z0-9-] joined by '/', e.g. math/fast-exp; no '..', no absolute path" >"$work/want.err"
  same "new '$bad': stderr" "$work/want.err" "$work/got.err"
done
[ -e "$work/escape" ] || [ -e /abs ] && fail "a refused id created something" || pass "refused ids create nothing"
# Into the ruleset itself (no --extra-rules): its first rule folder.
run "new into the ruleset" 0 "$gc2cl" rules new demo/in-ruleset --ruleset mini
[ -f "$work/mini/rules/demo/in-ruleset.yaml" ] && pass "written under the ruleset's rule folder" || fail "not in mini/rules/demo"
run "the ruleset still passes rules test" 0 "$gc2cl" rules test --ruleset mini

# --- rules lint reports what the schema forbids, each at file:line
mkdir -p "$work/badrules"
cat >"$work/badrules/bad.yaml" <<'X'
rules:
  - id: demo/bad
    phase: nophase
    scope: everywhere
    status: maybe
    description: x
    pattern: 'foo'
    colour: red
    examples:
      - input: 'a'
        expect: 'b'
        extra: 1
X
run "lint: invalid rule file" 2 "$gc2cl" rules lint --ruleset mini --extra-rules badrules
cat >"$work/want.err" <<'X'
badrules/bad.yaml:8:5: error[GC2CL-E003] rule demo/bad: unknown key 'colour'
  hint: known keys: id, phase, scope, status, description, note, pattern, replace, maps, where, inside, sees, repeat, message, hint, severity, code, examples, untouched
badrules/bad.yaml:12:9: error[GC2CL-E003] rule demo/bad: unknown key 'extra' in example
  hint: known keys: input, expect
badrules/bad.yaml:3:5: error[GC2CL-E006] rule demo/bad: phase 'nophase' is not declared in ruleset.yaml
  hint: declared phases: includes, builtins, cxx-lowering, host-api, report
badrules/bad.yaml:4:5: error[GC2CL-E005] rule demo/bad: invalid scope 'everywhere'
  hint: scope is host, device or all
badrules/bad.yaml:5:5: error[GC2CL-E005] rule demo/bad: invalid status 'maybe'
  hint: status is supported, partial or unsupported
badrules/bad.yaml:2:5: error[GC2CL-E011] rule demo/bad: rule has neither 'replace' nor 'message'
  hint: a report-only rule needs a message; a rewrite rule needs replace
X
same "lint: stderr" "$work/want.err" "$work/got.err"
echo "gc2cl rules lint: the ruleset has 6 errors" >"$work/want.out"
same "lint: stdout" "$work/want.out" "$work/got.out"

echo "$failures failure(s)"
[ $failures -eq 0 ]
