#!/usr/bin/env bash
# Every kernel-scope __local array must be per work-group. PoCL compiles each kernel into a shared
# object in its kernel cache; an array it failed to give each work-group (PoCL 3.1 does that when a
# `static inline` helper taking it stays out of line, see GC2CL_LOCAL_HELPER in gc2cl_device.h) is
# left there as a static variable named `kernel.array`, which all worker threads then share: wrong
# results only when two work-groups overlap in time. This looks for such variables after running
# the golden cases given, in a fresh PoCL cache, instead of waiting for the race.
# Usage: pocl_local_arrays.sh EXECUTABLE KERNEL_DIR [EXECUTABLE KERNEL_DIR ...]
# Exit 77 (skipped) only where the OpenCL platform is not PoCL.
set -euo pipefail
if ! clinfo -l 2>/dev/null | grep -qi "portable computing language\|pthread\|pocl"; then
  echo "not PoCL: skipped"
  exit 77
fi
command -v nm >/dev/null || { echo "pocl_local_arrays: nm (binutils) is missing" >&2; exit 1; }
cache=$(mktemp -d)
trap 'rm -rf "$cache"' EXIT
while [ $# -ge 2 ]; do
  echo "== $1"
  POCL_CACHE_DIR=$cache POCL_KERNEL_CACHE=1 GC2CL_KERNEL_DIR=$2 "$1" >/dev/null
  shift 2
done
mapfile -t binaries < <(find "$cache" -name '*.so')
if [ ${#binaries[@]} -eq 0 ]; then
  echo "pocl_local_arrays: PoCL's kernel cache in $cache holds no kernel binaries: nothing was checked" >&2
  exit 1
fi
bad=0
for so in "${binaries[@]}"; do
  # Data symbols `kernel.variable`: clang names a kernel's own static variables that way.
  while read -r _ kind name; do
    case "$kind" in [bBdD]) ;; *) continue ;; esac
    [[ "$name" =~ ^[A-Za-z_][A-Za-z0-9_]*\.[A-Za-z_][A-Za-z0-9_.]*$ ]] || continue
    echo "shared by all work-groups: $name (${so#"$cache"/})"
    bad=1
  done < <(nm "$so")
done
echo "pocl_local_arrays: ${#binaries[@]} kernel binaries checked"
exit $bad
