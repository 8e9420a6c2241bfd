#!/bin/sh
# Compiles every .cu of the GPU Coder export with `nvcc -c` (no GPU needed), against the minimal
# MathWorks-header stand-ins in nvcc_stubs/. Exit 77 (CTest "skipped") when nvcc is absent.
# Usage: nvcc_compile.sh NVCC EXPORT_DIR STUB_DIR OUT_DIR
nvcc="$1"; export_dir="$2"; stub_dir="$3"; out_dir="$4"
if [ -z "$nvcc" ] || [ ! -x "$nvcc" ]; then
  echo "nvcc not found: skipped"
  exit 77
fi
mkdir -p "$out_dir" || exit 1
status=0
for cu in "$export_dir"/*.cu "$export_dir"/examples/*.cu; do
  [ -e "$cu" ] || continue  # an export without examples/ (a Simulink ERT export has ert_main.cu)
  obj="$out_dir/$(basename "$cu" .cu).o"
  echo "nvcc -c $cu"
  "$nvcc" -c -std=c++17 --fmad=false -Xcompiler -Wall -Werror all-warnings \
      -I"$export_dir" -I"$stub_dir" "$cu" -o "$obj" || status=1
done
exit $status
