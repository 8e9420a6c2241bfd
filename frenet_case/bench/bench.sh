#!/bin/sh
# Per-cycle timing of the Frenet variants: for each candidate count, RUNS closed-loop runs of 45
# cycles per variant, the variants interleaved so that machine load hits them alike. Prints
# frenet_run's summary line per run (median/max/min ms per cycle over the 45 cycles).
# usage: bench.sh FRENET_RUN [RUNS] [CANDIDATES...]   (default: 5 runs, 4000 and 50000)
# Variants: $FRENET_VARIANTS (default "baseline handwritten", add translated when built).
run="$1"; shift
runs="${1:-5}"; [ $# -gt 0 ] && shift
counts="${*:-4000 50000}"
variants="${FRENET_VARIANTS:-baseline handwritten}"
echo "# $(date -u +%FT%TZ) $(nproc) cores, load: $(cut -d' ' -f1-3 /proc/loadavg)"
for n in $counts; do
  i=0
  while [ $i -lt "$runs" ]; do
    for v in $variants; do
      "$run" --variant "$v" --candidates "$n" --cycles 45 --warmup 1 || exit 1
    done
    i=$((i + 1))
  done
done
echo "# end $(date -u +%FT%TZ), load: $(cut -d' ' -f1-3 /proc/loadavg)"
