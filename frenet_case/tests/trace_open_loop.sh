#!/bin/sh
# frenet_run end to end: the baseline's closed-loop trace and input states, then VARIANT fed those
# states open loop with --open-loop; the two traces must be identical line for line (the variant's
# costs are bit-identical to the baseline's when it disables FP contraction, as the hand port does).
# Exit 77 (skipped) when the variant is not built or has no OpenCL device.
# usage: trace_open_loop.sh FRENET_RUN VARIANT CANDIDATES WORK_DIR
run="$1"; variant="$2"; candidates="$3"; dir="$4"
mkdir -p "$dir" || exit 1
"$run" --variant baseline --candidates "$candidates" --trace --dump-states "$dir/states.txt" \
    > "$dir/baseline.trace" || exit 1
"$run" --variant "$variant" --candidates "$candidates" --trace --open-loop "$dir/states.txt" \
    > "$dir/$variant.trace"
rc=$?
[ $rc -eq 3 ] && { echo "$variant not available: skipped"; exit 77; }
[ $rc -eq 0 ] || exit 1
[ "$(wc -l < "$dir/baseline.trace")" -eq 45 ] || { echo "expected 45 trace lines"; exit 1; }
diff "$dir/baseline.trace" "$dir/$variant.trace" && echo "$variant: 45 identical trace lines"
