#!/usr/bin/env bash
# The cache folder is bounded: with a tiny GC2CL_CACHE_MAX two translations leave the verify area
# under the cap; `gc2cl cache prune` removes entries of other gc2cl binaries or versions and keeps
# this one's; `gc2cl cache clear` removes gc2cl's entries only (other files stay, symlinks are not
# followed); a bad GC2CL_CACHE_MAX is a usage error for `gc2cl cache`, the default for translate.
#   tests/cli/cache_test.sh GC2CL SOURCE_ROOT
set -uo pipefail
gc2cl=$(realpath "${1:?usage: cache_test.sh GC2CL SOURCE_ROOT}")
root=$(realpath "${2:?usage: cache_test.sh GC2CL SOURCE_ROOT}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# 100K: below the ~110 KB a first translation of shared_barrier stores with an OpenCL device
export GC2CL_CACHE_DIR=$work/cache GC2CL_CACHE_MAX=100K
cap=102400
# "  AREA: N entries, B bytes (...)..." -> "N B"
area() { sed -n "s/^  $1: \([0-9]*\) entr[a-z]*, \([0-9]*\) bytes.*/\1 \2/p" "$2"; }

for i in 1 2; do
  rm -rf "$work/out"
  "$gc2cl" translate "$root/tests/golden/shared_barrier/input" -o "$work/out" >"$work/t$i.out" 2>"$work/t$i.err"
  rc=$?
  [ $rc -eq 0 ] && pass "translate $i: exit 0" || { fail "translate $i: exit $rc"; cat "$work/t$i.err"; }
done

"$gc2cl" cache info >"$work/info1" 2>&1 && pass "cache info: exit 0" || fail "cache info: exit $?"
grep -qx "cache folder: $work/cache" "$work/info1" && pass "info names the folder" || { fail "info: folder"; cat "$work/info1"; }
read -r n bytes <<<"$(area verify "$work/info1")"
[ -n "$bytes" ] && [ "$bytes" -le $cap ] && [ "$n" -ge 1 ] && pass "verify area under the cap, not empty ($n entries, $bytes bytes)" \
  || { fail "verify area over the cap"; cat "$work/info1"; }
grep -q "cap $cap bytes (100.0 KiB, GC2CL_CACHE_MAX)" "$work/info1" && pass "info shows the cap" || fail "info: cap"
[ "$(area ruleset "$work/info1")" != "" ] && [ "$(area ruleset "$work/info1" | cut -d' ' -f1)" -eq 1 ] \
  && pass "one parsed ruleset" || { fail "ruleset entries"; cat "$work/info1"; }
grep -q "other gc2cl binaries" "$work/info1" && fail "nothing of other binaries yet" || pass "nothing of other binaries"

# Entries of other gc2cl binaries or versions, a file that is not gc2cl's and a symlink out.
mkdir -p "$work/cache/pch-0123456789abcdef" "$work/outside" "$work/cache/verify/cl"
echo old >"$work/cache/pch-0123456789abcdef/opencl_helper.h.gch"
echo old >"$work/cache/ruleset-0123456789abcdef.bin"
echo old >"$work/cache/ruleset-valid-1111111111111111-2222222222222222"
echo mine >"$work/cache/notes.txt"
echo precious >"$work/outside/keep"
ln -s "$work/outside" "$work/cache/pch-fedcba9876543210"
ln -s "$work/outside/keep" "$work/cache/verify/cl/ffffffffffffffffffffffffffffffff"
"$gc2cl" cache info >"$work/info2" 2>&1
grep -q "^  ruleset: 2 entries.*; 1 of other gc2cl binaries or versions$" "$work/info2" \
  && pass "info counts other binaries' entries" || { fail "info: other binaries"; cat "$work/info2"; }
"$gc2cl" cache prune >"$work/prune" 2>&1 && pass "cache prune: exit 0" || fail "cache prune: exit $?"
grep -q "pruned 3 entries" "$work/prune" && pass "prune removed the 3 foreign entries" || { fail "prune count"; cat "$work/prune"; }
[ ! -e "$work/cache/ruleset-0123456789abcdef.bin" ] && [ ! -e "$work/cache/pch-0123456789abcdef" ] \
  && [ ! -e "$work/cache/ruleset-valid-1111111111111111-2222222222222222" ] && pass "foreign entries gone" \
  || fail "foreign entries left"
"$gc2cl" cache info >"$work/info3" 2>&1
[ "$(area ruleset "$work/info3")" = "$(area ruleset "$work/info1")" ] \
  && [ "$(area ruleset-valid "$work/info3")" = "$(area ruleset-valid "$work/info1")" ] \
  && [ "$(area verify "$work/info3")" = "$(area verify "$work/info1")" ] \
  && pass "this binary's entries stay" || { fail "prune removed this binary's entries"; diff "$work/info1" "$work/info3"; }
rm -rf "$work/out"
"$gc2cl" translate "$root/tests/golden/shared_barrier/input" -o "$work/out" >"$work/t3.out" 2>&1 \
  && pass "translate after prune" || fail "translate after prune"

"$gc2cl" cache clear >"$work/clear" 2>&1 && pass "cache clear: exit 0" || fail "cache clear: exit $?"
"$gc2cl" cache info >"$work/info4" 2>&1
[ "$(grep -c ': 0 entries, 0 bytes' "$work/info4")" -eq 5 ] && pass "clear empties every area" \
  || { fail "clear left entries"; cat "$work/info4"; }
[ "$(ls "$work/cache" | sort | tr '\n' ' ')" = "notes.txt pch-fedcba9876543210 verify " ] \
  && pass "clear leaves what is not gc2cl's" || { fail "clear: what is left"; ls -la "$work/cache"; }
[ "$(cat "$work/outside/keep" 2>/dev/null)" = precious ] && pass "clear follows no symlink" || fail "symlink followed"

mkdir -p "$work/cache2" "$work/elsewhere/cl"
echo precious >"$work/elsewhere/cl/eeeeeeeeeeeeeeeeeeeeeeeeeeeeeeee"
ln -s "$work/elsewhere" "$work/cache2/verify"
GC2CL_CACHE_DIR=$work/cache2 "$gc2cl" cache clear >/dev/null 2>&1
[ -f "$work/elsewhere/cl/eeeeeeeeeeeeeeeeeeeeeeeeeeeeeeee" ] && pass "clear does not empty a verify/ symlinked elsewhere" \
  || fail "clear followed verify/ out of the folder"

# Usage and bad values.
"$gc2cl" cache >/dev/null 2>&1; rc=$?
[ $rc -eq 1 ] && pass "cache without action: exit 1" || fail "cache without action: exit $rc"
"$gc2cl" cache purge >/dev/null 2>"$work/bad.err"; rc=$?
[ $rc -eq 1 ] && grep -q "unknown cache action 'purge'" "$work/bad.err" && pass "unknown action: exit 1" \
  || fail "unknown action: exit $rc"
GC2CL_CACHE_MAX=lots "$gc2cl" cache info >/dev/null 2>"$work/max.err"; rc=$?
[ $rc -eq 1 ] && grep -q "GC2CL_CACHE_MAX='lots' is not a size" "$work/max.err" && pass "bad GC2CL_CACHE_MAX: exit 1" \
  || { fail "bad GC2CL_CACHE_MAX: exit $rc"; cat "$work/max.err"; }
rm -rf "$work/out"
GC2CL_CACHE_MAX=lots "$gc2cl" translate "$root/tests/golden/shared_barrier/input" -o "$work/out" >/dev/null 2>&1; rc=$?
[ $rc -eq 0 ] && pass "translate keeps the default cap for a bad GC2CL_CACHE_MAX" || fail "translate, bad cap: exit $rc"

[ $failures -eq 0 ] && echo "cache_test: all passed" || echo "cache_test: $failures failed"
[ $failures -eq 0 ]
