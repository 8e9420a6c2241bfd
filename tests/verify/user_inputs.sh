#!/bin/sh
# usage: user_inputs.sh GC2CL EXPORT INCLUDE WORK — `--inputs FILE`: the bytes of a seeded run fed
# back as a user's file give one passing "user" run; a file of the wrong size is refused (exit 2).
set -u
gc2cl=$1 export=$2 include=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
"$gc2cl" verify "$export" --include "$include" --runs 1 -o "$work/seeded" --report "$work/seeded.json" >/dev/null 2>&1
in=$(ls "$work"/seeded/*-0.in)
"$gc2cl" verify "$export" --include "$include" --inputs "$in" --report "$work/user.json" 2>&1; echo "exit=$?"
head -c 5 "$in" > "$work/short.in"
"$gc2cl" verify "$export" --include "$include" --inputs "$work/short.in" --report "$work/short.json" 2>&1; echo "exit=$?"
