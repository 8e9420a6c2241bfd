#!/bin/sh
# usage: deterministic.sh GC2CL EXPORT INCLUDE WORK — verify twice with one seed; the inputs and
# the reference's outputs must be byte-identical (and non-empty).
set -eu
gc2cl=$1 export=$2 include=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
for i in 1 2; do
  "$gc2cl" verify "$export" --include "$include" --seed 7 -o "$work/w$i" --report "$work/r$i.json" >/dev/null 2>&1
done
n=0
for f in "$work"/w1/*.in "$work"/w1/*.reference.out; do
  g="$work/w2/$(basename "$f")"
  [ -s "$f" ] || { echo "empty: $f"; exit 1; }
  cmp "$f" "$g"
  n=$((n + 1))
done
[ "$n" -ge 8 ] || { echo "only $n files compared"; exit 1; }
echo "deterministic: $n files identical"
