#!/bin/sh
# The Frenet case's main command (issue 5 item 8): installs what is missing (tools/setup.sh),
# configures and builds (which translates the export with the just-built gc2cl), then runs the
# three variants for 45 cycles on PoCL, interleaved, and prints per variant the median and max
# time per cycle and the speed-up over the sequential baseline.
# usage: frenet_case/run_all.sh [BUILD_DIR] [CANDIDATES] [REPEAT]   (default build, 4000, 3)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
candidates=${2:-4000}
repeat=${3:-3}
"$root/tools/setup.sh"
cmake -S "$root" -B "$build" -G Ninja
cmake --build "$build" --target frenet_bench frenet_run
"$build/frenet_case/frenet_bench" --variants baseline,translated,handwritten \
  --candidates "$candidates" --cycles 45 --repeat "$repeat"
