#!/usr/bin/env bash
# --jobs N gives byte-identical out-dirs (report, diff and SARIF included) for N = 1, 2, 4 on the
# Frenet export, every golden input and a generated many-file export; --quiet prints errors only;
# --verbose adds one line per file and the rule hit summary; no progress line when stderr is not a
# terminal.
#   tests/cli/jobs_test.sh GC2CL SOURCE_ROOT
set -uo pipefail
gc2cl=$(realpath "${1:?usage: jobs_test.sh GC2CL SOURCE_ROOT}")
root=$(realpath "${2:?usage: jobs_test.sh GC2CL SOURCE_ROOT}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

exports=("$root/frenet_case/gpucoder_export")
for d in "$root"/tests/golden/*/input; do exports+=("$d"); done
python3 "$root/bench/gen_export.py" --lines 20000 --lines-per-file 400 --out "$work/many" >/dev/null &&
  exports+=("$work/many") || fail "bench/gen_export.py"
n=0
for exp in "${exports[@]}"; do
  n=$((n + 1))
  name=$(basename "$(dirname "$exp")")/$(basename "$exp")
  target=pocl-cpu
  [ -f "$exp/../target" ] && target=$(cat "$exp/../target")
  for j in 1 2 4; do
    # The same out-dir name for every N: the summary line names it.
    rm -rf "$work/out"
    "$gc2cl" translate "$exp" -o "$work/out" --target "$target" --jobs $j --diff "$work/d$j.diff" \
      --sarif "$work/s$j.sarif" >"$work/o$j.txt" 2>"$work/e$j.txt"
    echo "rc=$?" >>"$work/o$j.txt"
    # The time spent verifying differs from run to run: the only part that may.
    sed -i '/^gc2cl: verification took: /d' "$work/o$j.txt"
    rm -rf "$work/out$j" && mv "$work/out" "$work/out$j"
  done
  ok=1
  for j in 2 4; do
    diff -r "$work/out1" "$work/out$j" >/dev/null || { fail "$name: out-dir differs with --jobs $j"; ok=0; }
    cmp -s "$work/d1.diff" "$work/d$j.diff" || { fail "$name: --diff differs with --jobs $j"; ok=0; }
    cmp -s "$work/s1.sarif" "$work/s$j.sarif" || { fail "$name: --sarif differs with --jobs $j"; ok=0; }
    cmp -s "$work/o1.txt" "$work/o$j.txt" || { fail "$name: stdout differs with --jobs $j"; ok=0; }
    cmp -s "$work/e1.txt" "$work/e$j.txt" || { fail "$name: stderr differs with --jobs $j"; ok=0; }
  done
  [ $ok -eq 1 ] && pass "$name: identical for --jobs 1, 2, 4"
done
[ "$(find "$work/out1" -name '*.cpp' | wc -l)" -gt 0 ] || fail "no output checked"
files=$(find "$work/many" -name '*.cu' | wc -l)
[ "$files" -ge 20 ] && pass "the generated export has $files TUs" || fail "generated export too small ($files)"

# --quiet: nothing on stdout, errors only on stderr (the leftover export has warnings only).
exp="$root/tests/cli/data/leftover_export"
rm -rf "$work/q"
"$gc2cl" translate "$exp" -o "$work/q" --quiet >"$work/q.out" 2>"$work/q.err"
rc=$?
[ $rc -eq 0 ] && pass "--quiet: exit 0" || fail "--quiet: exit $rc"
[ -s "$work/q.out" ] && fail "--quiet printed on stdout: $(cat "$work/q.out")" || pass "--quiet: stdout empty"
[ -s "$work/q.err" ] && fail "--quiet printed warnings: $(head -3 "$work/q.err")" || pass "--quiet: no warnings"
rm -rf "$work/q"
"$gc2cl" translate "$exp" -o "$work/q" >"$work/n.out" 2>"$work/n.err"
[ -s "$work/n.err" ] && pass "without --quiet the warnings are printed" || fail "leftover export gives no warnings"
rm -rf "$work/q"
"$gc2cl" translate "$exp" -o "$work/q" --quiet --verbose >/dev/null 2>&1
[ $? -eq 1 ] && pass "--quiet --verbose is a usage error" || fail "--quiet --verbose accepted"
"$gc2cl" translate "$exp" -o "$work/q" --jobs x >/dev/null 2>&1
[ $? -eq 1 ] && pass "--jobs x is a usage error" || fail "--jobs x accepted"

# --verbose: the file lines and the rule summary, then the normal summary.
rm -rf "$work/v"
"$gc2cl" translate "$root/frenet_case/gpucoder_export" -o "$work/v" --verbose >"$work/v.out" 2>"$work/v.err"
grep -qx 'gc2cl: frenet_planner.cu -> frenet_planner.cpp frenet_planner.cl' "$work/v.out" &&
  pass "--verbose: per-file line" || fail "--verbose: no per-file line"
grep -q '^gc2cl: rules: [0-9]* of [0-9]* fired$' "$work/v.out" && pass "--verbose: rule summary" || fail "--verbose: no rule summary"
grep -v '^gc2cl: verification took: ' "$work/v.out" | tail -2 | head -1 | grep -q '^gc2cl: translated ' &&
  pass "--verbose: summary last" || fail "--verbose: summary"
# Not a terminal: no progress line (no carriage return anywhere).
grep -q $'\r' "$work/e1.txt" "$work/v.err" && fail "progress line written to a non-terminal" || pass "no progress line off a terminal"
if command -v script >/dev/null; then
  rm -rf "$work/t"
  # A terminal as a user has one: progress is off by itself under CI=... or TERM=dumb.
  env -u CI TERM=xterm script -qfec "'$gc2cl' translate '$work/many' -o '$work/t'" "$work/tty.log" >/dev/null 2>&1
  grep -q 'translating .*files (' "$work/tty.log" && pass "progress line on a terminal" || fail "no progress line on a terminal"
fi

echo "$failures failure(s)"
[ $failures -eq 0 ]
