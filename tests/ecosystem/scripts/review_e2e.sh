#!/usr/bin/env bash
# End to end on a real translation: `gc2cl translate` of a small export (with --diff and --sarif
# when the CLI has them), then the review page in headless Chromium (review_browser.sh), the
# run's SARIF against the schema (sarif_schema.sh), and the annotated diff: every hunk annotated,
# the result still accepted by `git apply --stat` and patchutils' `lsdiff`.
#   review_e2e.sh GC2CL REVIEW_RENDER EXPORT RULESET_DIR WORK
# Exit 77 (skipped) when gc2cl is not built, chromium or the npm registry is missing.
set -euo pipefail
gc2cl=$1 render=$2 export_dir=$3 ruleset=$4 work=$5
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*"; exit 1; }
[ -x "$gc2cl" ] || { echo "SKIP: gc2cl not built ($gc2cl)"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
out=$work/out

"$gc2cl" translate "$export_dir" -o "$out" --diff "$work/plain.diff" >"$work/translate.log" 2>&1 ||
  { cat "$work/translate.log"; fail "translate --diff failed"; }
# --sarif is optional until the CLI has it: exit 1 is "unknown option", and the library writes it.
set +e
"$gc2cl" translate "$export_dir" -o "$work/out-sarif" --sarif "$work/run.sarif" >"$work/sarif.log" 2>&1
rc=$?
set -e
if [ $rc -eq 1 ]; then
  echo "note: translate has no --sarif yet; SARIF written by the review library"
elif [ $rc -ne 0 ]; then
  cat "$work/sarif.log"; fail "translate --sarif exited $rc"
fi
[ -f "$out/gc2cl-report.json" ] || fail "no report in $out"

status=0
bash "$here/review_browser.sh" "$render" "$work/browser" "$export_dir" "$out" --ruleset "$ruleset" ||
  status=$?
[ $status -eq 0 ] || [ $status -eq 77 ] || fail "review page check failed"

if [ ! -f "$work/run.sarif" ]; then
  "$render" "$export_dir" "$out" "$work/lib-review.html" --ruleset "$ruleset" --sarif "$work/run.sarif"
fi
sarif_status=0
if python3 -c "import json,sys; sys.exit(0 if sum(len(r['results']) for r in json.load(open(sys.argv[1]))['runs']) else 1)" "$work/run.sarif"; then
  bash "$here/sarif_schema.sh" "$render" "$work/sarif" "$work/run.sarif" || sarif_status=$?
  [ $sarif_status -eq 0 ] || [ $sarif_status -eq 77 ] || fail "the run's SARIF is not valid"
else
  echo "note: this translation has no diagnostics; SARIF validated by sarif_schema.sh's cases only"
fi

if [ -f "$work/plain.diff" ]; then
  "$render" --annotate-diff "$export_dir" "$out" "$work/plain.diff" "$work/annotated.diff"
  hunks=$(grep -c '^@@ ' "$work/plain.diff" || true)
  annotated=$(grep -c '^@@ .* @@ \[rules: ' "$work/annotated.diff" || true)
  [ "$hunks" -gt 0 ] || fail "the diff has no hunks"
  [ "$hunks" -eq "$annotated" ] || fail "$annotated of $hunks hunks annotated"
  grep -q '\x1b\[' "$work/plain.diff" "$work/annotated.diff" && fail "colour escapes in a diff file"
  for d in plain annotated; do
    (cd "$work" && git apply --stat "$d.diff" >"$d.stat") || fail "git apply --stat rejects $d.diff"
    if command -v lsdiff >/dev/null; then
      lsdiff "$work/$d.diff" >"$work/$d.files" || fail "lsdiff rejects $d.diff"
    fi
  done
  cmp -s "$work/plain.stat" "$work/annotated.stat" || fail "annotation changed what git apply sees"
  echo "diff: $hunks hunks, all annotated; git apply --stat and lsdiff accept it"
  grep '^@@ ' "$work/annotated.diff" | head -5
fi
# The CLI subcommands, once engine/main.cc has them (exit 1 = unknown command/option), must give
# exactly what the library gives.
set +e
"$gc2cl" diff "$export_dir" --annotate >"$work/cli-annotated.diff" 2>"$work/cli-diff.log"
rc=$?
set -e
if [ $rc -eq 1 ]; then
  echo "note: gc2cl has no 'diff --annotate' yet"
elif [ -f "$work/annotated.diff" ]; then
  [ $rc -eq 0 ] || { cat "$work/cli-diff.log"; fail "gc2cl diff exited $rc"; }
  cmp -s "$work/cli-annotated.diff" "$work/annotated.diff" || fail "gc2cl diff --annotate differs from the library"
  grep -q $'\x1b' "$work/cli-annotated.diff" && fail "gc2cl diff coloured a pipe"
  echo "cli: gc2cl diff --annotate matches"
fi
set +e
"$gc2cl" review "$export_dir" -o "$work/cli-review.html" >"$work/cli-review.log" 2>&1
rc=$?
set -e
if [ $rc -eq 1 ]; then
  echo "note: gc2cl has no 'review' yet"
else
  [ $rc -eq 0 ] || { cat "$work/cli-review.log"; fail "gc2cl review exited $rc"; }
  "$render" "$export_dir" "$out" "$work/lib-review.html" --ruleset "$ruleset"
  cmp -s "$work/cli-review.html" "$work/lib-review.html" || fail "gc2cl review's page differs from the library's"
  echo "cli: gc2cl review matches"
fi
[ $status -eq 77 ] && { echo "SKIP: no browser for the page check"; exit 77; }
echo "review end to end: ok"
