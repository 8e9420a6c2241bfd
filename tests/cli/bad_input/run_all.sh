#!/usr/bin/env bash
# Runs every bad-input case (or those whose folder name matches $2) and the determinism test
# against the gc2cl given as $1, printing one PASS/FAIL line per case and a summary.
#   tests/cli/bad_input/run_all.sh build/release/engine/gc2cl [REGEX]
# (CTest runs each case as its own test; this is the same thing for a quick look.)
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
gc2cl=${1:?usage: run_all.sh GC2CL [REGEX]}
filter=${2:-.}
pass=0 failed=()
for c in "$here"/cases/*/; do
  name=$(basename "$c")
  [[ "$name" =~ $filter ]] || continue
  if bash "$here/run_case.sh" --gc2cl "$gc2cl" "$c"; then pass=$((pass + 1)); else failed+=("$name"); fi
done
if [[ determinism =~ $filter ]]; then
  if bash "$here/determinism.sh" --gc2cl "$gc2cl" --source-root "$here/../../.."; then
    pass=$((pass + 1)); else failed+=(determinism); fi
fi
echo "bad_input: ${pass} passed, ${#failed[@]} failed${failed:+: ${failed[*]}}"
[ ${#failed[@]} -eq 0 ]
