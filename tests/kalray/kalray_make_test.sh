#!/usr/bin/env bash
# The Kalray build files of a translated export: `make -n` (a dry run: the kvx toolchain is not
# here) must compile every emitted .cpp and every helper-runtime source with kvx-linux-g++, link
# one program per examples/main.*, and turn every emitted .cl into a .pocl with kvx-poclcc.
# usage: kalray_make_test.sh GC2CL SOURCE_ROOT EXPORT
set -euo pipefail
gc2cl=$1 root=$2 export_dir=$3
command -v make >/dev/null || { echo "make not installed: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="$work/out"

if ! log=$("$gc2cl" translate "$export_dir" -o "$out" --target kalray-mppa-coolidge2 2>&1); then
  printf 'FAIL: gc2cl translate failed:\n%s\n' "$log"
  exit 1
fi
[ -f "$out/Makefile" ] || { echo "FAIL: no Makefile in the Kalray out-dir"; exit 1; }

plan=$(cd "$out" && make -n GC2CL_ROOT="$root")
failures=0
expect() {  # expect DESCRIPTION REGEX
  if ! grep -Eq -- "$2" <<<"$plan"; then
    echo "FAIL: $1 (no line matching: $2)"
    failures=$((failures + 1))
  fi
}
quote() { sed 's/[].[^$*+?(){}|/\\]/\\&/g' <<<"$1"; }

cd "$out"
cpp_count=0
while IFS= read -r cpp; do
  cpp=${cpp#./}
  obj="${cpp%.cpp}.o"
  expect "compiles $cpp" "^kvx-linux-g\+\+ .*-std=c\+\+17 .*-c -o $(quote "$obj") $(quote "$cpp")\$"
  cpp_count=$((cpp_count + 1))
done < <(find . -name '*.cpp' | sort)
cl_count=0
while IFS= read -r cl; do
  cl=${cl#./}
  expect "builds $cl into a .pocl" "^kvx-poclcc .*-cl-std=CL1\.2.* -o $(quote "${cl%.cl}.pocl") $(quote "$cl")\$"
  cl_count=$((cl_count + 1))
done < <(find . -name '*.cl' | sort)
for src in "$root"/helper_runtime/src/*.cc; do
  name=$(basename "$src" .cc)
  expect "compiles the runtime's $name.cc" "^kvx-linux-g\+\+ .*-c -o gc2cl_runtime/$name\.o $(quote "$src")\$"
done
while IFS= read -r main; do
  program=$(basename "${main%.*}")
  expect "links $program" "^kvx-linux-g\+\+ .* -o $program .*examples/$program\.o .*-lOpenCL"
done < <(find examples -maxdepth 1 -name 'main.cpp' 2>/dev/null)

[ "$cpp_count" -gt 0 ] || { echo "FAIL: the out-dir has no .cpp"; failures=$((failures + 1)); }
[ "$cl_count" -gt 0 ] || { echo "FAIL: the out-dir has no .cl"; failures=$((failures + 1)); }
echo "checked $cpp_count .cpp and $cl_count .cl files against make -n"
[ "$failures" -eq 0 ] || { printf '%s\n' "--- make -n printed:" "$plan"; exit 1; }
echo "1 passed, 0 failed"
