#!/bin/sh
# frenet_case/translated/ is gc2cl's output for gpucoder_export/, checked in for review: the
# pocl-cpu translation at the top, the Kalray target's (packed) in kalray-mppa-coolidge2/.
# usage: translated_fresh.sh check|refresh GC2CL EXPORT_DIR TRANSLATED_DIR
#   check    translate into a temporary folder with this GC2CL and compare byte for byte (exit 1
#            and a diff when the checked-in output is stale)
#   refresh  replace the checked-in output with this GC2CL's (then review `git diff`)
set -eu
mode=$1 gc2cl=$2 export_dir=$3 out=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$gc2cl" translate "$export_dir" -o "$tmp/pocl-cpu" --target pocl-cpu --force >/dev/null 2>&1
"$gc2cl" translate "$export_dir" -o "$tmp/kalray" --target kalray-mppa-coolidge2 --force >/dev/null 2>&1
k=kalray-mppa-coolidge2
case $mode in
  check)
    status=0
    diff -r -x "$k" -x README.md "$tmp/pocl-cpu" "$out" || status=1
    diff -r "$tmp/kalray" "$out/$k" || status=1
    if [ $status -ne 0 ]; then
      echo "frenet_case/translated/ is stale: refresh it with 'cmake --build <build> --target frenet_translated_refresh' and review the diff" >&2
    fi
    exit $status ;;
  refresh)
    mkdir -p "$out"
    find "$out" -mindepth 1 -maxdepth 1 ! -name README.md ! -name "$k" -exec rm -rf {} +
    rm -rf "$out/$k"
    cp -R "$tmp/pocl-cpu/." "$out/"
    cp -R "$tmp/kalray" "$out/$k"
    echo "refreshed $out" ;;
  *) echo "usage: translated_fresh.sh check|refresh GC2CL EXPORT_DIR TRANSLATED_DIR" >&2; exit 2 ;;
esac
