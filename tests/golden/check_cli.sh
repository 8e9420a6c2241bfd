#!/usr/bin/env bash
# Runs `gc2cl translate` on a golden case's input/ and compares every translated source in
# expected/ (.cpp, .cl, headers) with the CLI's out-dir byte for byte: the shipped pipeline must
# produce exactly what the golden driver produced.
#   check_cli.sh GC2CL CASE_DIR OUT_DIR
set -euo pipefail
gc2cl=$1 case_dir=$2 out=$3
target=pocl-cpu
[ -f "$case_dir/target" ] && target=$(cat "$case_dir/target")
rm -rf "$out"
mkdir -p "$(dirname "$out")"
status=0
if ! "$gc2cl" translate "$case_dir/input" -o "$out" --target "$target" >"$out.log" 2>&1; then
  echo "gc2cl translate failed:"; cat "$out.log"
  exit 1
fi
while IFS= read -r f; do
  rel=${f#"$case_dir/expected/"}
  case "$rel" in diagnostics.txt|kernels.txt) continue ;; esac
  if ! cmp -s "$f" "$out/$rel"; then
    echo "gc2cl translate differs from expected/$rel"
    diff -u "$f" "$out/$rel" | head -40 || true
    status=1
  fi
done < <(find "$case_dir/expected" -type f | sort)
# Nothing emitted beyond expected/ but the build files and the report.
while IFS= read -r f; do
  rel=${f#"$out/"}
  case "$rel" in CMakeLists.txt|Makefile|gc2cl-report.json) continue ;; esac
  if [ ! -e "$case_dir/expected/$rel" ]; then
    echo "gc2cl translate emitted $rel, which expected/ does not have"
    status=1
  fi
done < <(find "$out" -type f | sort)
[ $status -eq 0 ] && echo "$(basename "$case_dir"): gc2cl translate matches expected/"
exit $status
