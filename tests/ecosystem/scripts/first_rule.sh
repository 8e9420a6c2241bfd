#!/usr/bin/env bash
# Executes docs/write-your-first-rule.md: extracts the blocks marked <!-- first-rule:KIND NAME -->
# (the rule file, the export kernel, the expected output line), then runs what the guide says:
# `rules lint` and `rules test` with --extra-rules, the broken-template lint error it promises, and
# `translate` with and without the rule, checking the rewrite, the report's hit count and provenance.
#   first_rule.sh GC2CL GUIDE.md RTWTYPES_H WORK
# Exit 77 (skipped) when the gc2cl binary is not built.
set -euo pipefail
gc2cl=$1 guide=$2 rtwtypes=$3 work=$4
fail() { echo "FAIL: $*"; exit 1; }
[ -x "$gc2cl" ] || { echo "SKIP: gc2cl not built ($gc2cl)"; exit 77; }
rm -rf "$work" && mkdir -p "$work/my-rules" "$work/export"

python3 - "$guide" "$work" <<'PY'
import os, re, sys
guide, work = sys.argv[1], sys.argv[2]
text = open(guide, encoding="utf-8").read()
blocks = re.findall(r"<!-- first-rule:(\w+) (\S+) -->\n```\w*\n(.*?)```", text, re.S)
kinds = {}
for kind, name, body in blocks:
    kinds.setdefault(kind, []).append((name, body))
    dest = {"rule": "my-rules", "export": "export", "expect": "expect"}[kind]
    path = os.path.join(work, dest, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, "w", encoding="utf-8").write(body)
for kind in ("rule", "export", "expect"):
    if kind not in kinds:
        sys.exit(f"FAIL: the guide has no <!-- first-rule:{kind} ... --> block")
print("extracted:", ", ".join(f"{k} {n}" for k, v in sorted(kinds.items()) for n, _ in v))
PY
cat >"$work/export/demo.h" <<'H'
#ifndef DEMO_H
#define DEMO_H
#include "rtwtypes.h"
extern real_T my_fast_sqrt(real_T x);
extern void demo(const real_T x[256], real_T y[256]);
#endif
H
cp "$rtwtypes" "$work/export/rtwtypes.h"

"$gc2cl" rules lint --extra-rules "$work/my-rules" >"$work/lint.log" 2>&1 ||
  { cat "$work/lint.log"; fail "rules lint rejected the guide's rule"; }
"$gc2cl" rules test --extra-rules "$work/my-rules" >"$work/test.log" 2>&1 ||
  { cat "$work/test.log"; fail "rules test failed with the guide's rule"; }

# The guide promises: ${y} in replace is an undefined-hole error naming the rule, before any input.
mkdir -p "$work/broken/crl"
sed 's/native_sqrt(${x})/native_sqrt(${y})/' "$work/my-rules/crl/fast-sqrt.yaml" >"$work/broken/crl/fast-sqrt.yaml"
set +e
"$gc2cl" rules lint --extra-rules "$work/broken" >"$work/broken.log" 2>&1
rc=$?
set -e
[ $rc -eq 2 ] || { cat "$work/broken.log"; fail "lint of the broken rule exited $rc, not 2"; }
grep -q "GC2CL-E010" "$work/broken.log" && grep -q "crl/fast-sqrt" "$work/broken.log" &&
  grep -q "fast-sqrt.yaml:" "$work/broken.log" ||
  { cat "$work/broken.log"; fail "lint error does not name code, rule and file:line"; }

"$gc2cl" translate "$work/export" -o "$work/out" --extra-rules "$work/my-rules" >"$work/translate.log" 2>&1 ||
  { cat "$work/translate.log"; fail "translate with the guide's rule failed"; }
"$gc2cl" translate "$work/export" -o "$work/out-plain" >"$work/translate-plain.log" 2>&1 || true

python3 - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
failures = []
for name in os.listdir(f"{work}/expect"):
    expected = open(f"{work}/expect/{name}", encoding="utf-8").read().strip("\n")
    out = open(f"{work}/out/{name}", encoding="utf-8").read()
    if expected not in out:
        failures.append(f"{name} lacks the guide's line:\n{expected}\n--- {name} is:\n{out}")
    plain = f"{work}/out-plain/{name}"
    if os.path.exists(plain) and expected in open(plain, encoding="utf-8").read():
        failures.append(f"{name} has the line even without the rule: the test proves nothing")
report = json.load(open(f"{work}/out/gc2cl-report.json", encoding="utf-8"))
hits = report.get("rules", {}).get("crl/fast-sqrt")
if hits != 1:
    failures.append(f"report counts crl/fast-sqrt {hits} times, not 1")
prov = [r for recs in report.get("provenance", {}).values() for r in recs if r.get("rule") == "crl/fast-sqrt"]
if len(prov) != 1:
    failures.append(f"{len(prov)} provenance records for crl/fast-sqrt, not 1")
for f in failures:
    print("FAIL:", f)
if not failures:
    print("first-rule guide: lint, test, broken-template error, translate, report: all as written")
sys.exit(1 if failures else 0)
PY
