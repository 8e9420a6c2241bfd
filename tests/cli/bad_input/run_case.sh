#!/usr/bin/env bash
# Runs one bad-input case (a folder under tests/cli/bad_input/cases/) against a built gc2cl and
# checks everything the reliability contract promises for it:
#   - the exit code (`rc:`);
#   - the exact stderr (`stderr.txt`, compared byte for byte; `stdout.txt` too when present, the
#     summary line) and, independently of it, the lines
#     that must appear (`must:`: file:line:col, code, rule id) and must not (`must_not:`);
#   - the work folder (export, rulesets, anything outside OUT) is byte-identical afterwards:
#     types, modes, symlink targets and SHA-256 of every file, checksummed before and after;
#   - `outcome: refused`: no OUT and no partial or temporary output anywhere;
#     `outcome: translated`: OUT exists and holds no temporary files;
#   - no hang (`timeout:`, default 60 s) and no crash (a signal is never an accepted exit code);
#   - `check:` lines, run in the work folder afterwards, all exit 0.
#
# Usage: run_case.sh --gc2cl PATH [--accept] CASE_DIR
#   --accept   write the actual stderr to CASE_DIR/stderr.txt (review the diff before committing).
#
# case.txt format (one key per line, `#` comments; keys may repeat where it makes sense):
#   args: translate export -o out ...   gc2cl arguments, run in the work folder (relative paths)
#   export: ok                          start export/ as a copy of export_ok/ (a valid small TU)
#   rc: N                               expected exit code
#   outcome: refused | translated
#   setup: SHELL                        run in the work folder before checksumming (repeatable)
#   check: SHELL                        run in the work folder after gc2cl (repeatable)
#   must: TEXT / must_not: TEXT         fixed strings searched for in stderr (repeatable)
#   must_stdout: TEXT                   a fixed string searched for in stdout (the summary)
#   ulimit_f: BLOCKS                    file-size limit for gc2cl (SIGXFSZ ignored: writes fail)
#   run_as: nobody                      run gc2cl unprivileged, so that permissions apply
#   timeout: SECONDS
#   verify: default                     keep gc2cl's default verification (else --no-check is added),
#                                       with a verification cache of the case's own
#   env: NAME=VALUE                     set for gc2cl (repeatable), e.g. GC2CL_BUILD_TIMEOUT=2
#   requires: opencl                    skipped (exit 77) without an OpenCL platform (ICD file)
#   stderr: loose                       no stderr.txt/stdout.txt to match (timings, the machine's
#                                       OpenCL platform): only must:/must_not: lines are checked
# The work folder starts as a copy of CASE_DIR/files/ over a copy of the shared ruleset/
# (tests/cli/bad_input/ruleset, a small stable ruleset, so the messages do not change with the
# built-in rules), its targets/ and an `outside/` folder holding a marker file that must never reach OUT.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
gc2cl=""
accept=0
case_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --gc2cl) gc2cl=$2; shift 2 ;;
    --accept) accept=1; shift ;;
    *) case_dir=$1; shift ;;
  esac
done
if [ -z "$gc2cl" ] || [ -z "$case_dir" ] || [ ! -f "$case_dir/case.txt" ]; then
  echo "usage: run_case.sh --gc2cl PATH [--accept] CASE_DIR (with CASE_DIR/case.txt)" >&2
  exit 2
fi
gc2cl=$(cd "$(dirname "$gc2cl")" && pwd)/$(basename "$gc2cl")
case_dir=$(cd "$case_dir" && pwd)
name=$(basename "$case_dir")

# --- read case.txt
args="" export_ok=0 rc_want="" outcome="" ulimit_f="" run_as="" timeout_s=60 verify="" loose=0 requires=""
setups=() checks=() musts=() must_nots=() envs=() must_stdouts=()
while IFS= read -r line || [ -n "$line" ]; do
  case "$line" in ''|'#'*) continue ;; esac
  key=${line%%:*}
  value=${line#*:}
  value=${value# }
  case "$key" in
    args) args=$value ;;
    export) [ "$value" = ok ] && export_ok=1 ;;
    rc) rc_want=$value ;;
    outcome) outcome=$value ;;
    setup) setups+=("$value") ;;
    check) checks+=("$value") ;;
    must) musts+=("$value") ;;
    must_not) must_nots+=("$value") ;;
    must_stdout) must_stdouts+=("$value") ;;
    ulimit_f) ulimit_f=$value ;;
    run_as) run_as=$value ;;
    timeout) timeout_s=$value ;;
    verify) verify=$value ;;
    env) envs+=("$value") ;;
    requires) requires=$value ;;
    stderr) [ "$value" = loose ] && loose=1 ;;
    *) echo "$name: case.txt: unknown key '$key'" >&2; exit 2 ;;
  esac
done < "$case_dir/case.txt"
if [ -z "$args" ] || [ -z "$rc_want" ] || { [ "$outcome" != refused ] && [ "$outcome" != translated ]; }; then
  echo "$name: case.txt needs args:, rc: and outcome: refused|translated" >&2
  exit 2
fi

if [ "$requires" = opencl ] && ! ls "${OCL_ICD_VENDORS:-/etc/OpenCL/vendors}"/*.icd >/dev/null 2>&1; then
  echo "SKIP $name: no OpenCL platform"
  exit 77
fi

failures=()
fail() { failures+=("$*"); }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/gc2cl-bad-input.XXXXXX")
cleanup() { chmod -R u+rwX "$tmp" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
work=$tmp/work
mkdir "$work"
chmod 755 "$tmp" "$work"
stdout_file=$tmp/stdout
stderr_file=$tmp/stderr
cp -R "$here/ruleset" "$work/ruleset"
cp -R "$here/targets" "$work/targets"
mkdir -p "$work/outside"
printf 'GC2CL_OUTSIDE_MARKER: this file is outside the export and must never be read into OUT\n' \
  > "$work/outside/secret.cu"
[ "$export_ok" = 1 ] && cp -R "$here/export_ok" "$work/export"
if [ -d "$case_dir/files" ]; then cp -R "$case_dir/files/." "$work/"; fi
chmod -R a+rX "$work"
[ "$run_as" = nobody ] && chmod 777 "$work"

export GC2CL="$gc2cl"   # setup lines may run gc2cl itself (e.g. to make a gc2cl out-dir)
for cmd in "${setups[@]}"; do
  if ! (cd "$work" && bash -c "$cmd"); then
    echo "$name: setup failed: $cmd" >&2
    exit 2
  fi
done

# Manifest of everything in the work folder: type, mode, path, link target, and a SHA-256 per
# regular file (root reads chmod-000 files too). `out` is left out only when the case expects a
# translation there.
manifest() {
  local prune=()
  [ "$outcome" = translated ] && prune=(-path ./out -prune -o)
  (cd "$work" && find . "${prune[@]}" -printf '%y %m %p -> %l\n' | LC_ALL=C sort &&
    find . "${prune[@]}" -type f -print0 | LC_ALL=C sort -z | xargs -0 -r sha256sum)
}
out_existed=0
[ -e "$work/out" ] || [ -L "$work/out" ] && out_existed=1
before=$(manifest)

# --- run gc2cl
read -r -a argv <<< "$args"
# These cases pin input handling; verification (OpenCL builds, host compiles) has its own tests
# (tests/cli/check_test.sh) and would depend on the machine's OpenCL platform here.
# `verify: default` cases are about hostile input to those compilers.
if [ "${argv[0]}" = translate ] && [[ " $args " != *" --check "* ]] && [ "$verify" != default ]; then
  argv+=(--no-check)
fi
[ "$verify" = default ] && envs+=("GC2CL_CACHE_DIR=$tmp/cache")
runner=()
[ "$run_as" = nobody ] && runner=(setpriv --reuid=65534 --regid=65534 --clear-groups)
(
  cd "$work" || exit 125
  trap '' XFSZ
  [ -n "$ulimit_f" ] && ulimit -f "$ulimit_f"
  exec timeout -s KILL "$timeout_s" env "${envs[@]}" "${runner[@]}" "$gc2cl" "${argv[@]}"
) > "$stdout_file" 2> "$stderr_file"
rc=$?

if [ "$rc" = 137 ]; then fail "gc2cl hung: killed after ${timeout_s} s"; fi
if [ "$rc" -gt 128 ] && [ "$rc" != 137 ]; then fail "gc2cl died from signal $((rc - 128))"; fi
if grep -qE 'AddressSanitizer|UndefinedBehaviorSanitizer|LeakSanitizer|runtime error:' "$stderr_file"; then
  fail "sanitizer report in stderr"
fi
[ "$rc" = "$rc_want" ] || fail "exit code $rc, expected $rc_want"

for m in "${musts[@]}"; do
  grep -qF -- "$m" "$stderr_file" || fail "stderr lacks: $m"
done
for m in "${must_stdouts[@]}"; do
  grep -qF -- "$m" "$stdout_file" || fail "stdout lacks: $m"
done
for m in "${must_nots[@]}"; do
  grep -qF -- "$m" "$stderr_file" && fail "stderr must not contain: $m"
done
if grep -qF GC2CL_OUTSIDE_MARKER "$stderr_file" "$stdout_file"; then
  fail "content from outside the export was printed"
fi

if [ "$accept" = 1 ] && [ "$loose" != 1 ]; then
  cp "$stderr_file" "$case_dir/stderr.txt"
  cp "$stdout_file" "$case_dir/stdout.txt"
  echo "$name: accepted stderr ($(wc -l < "$stderr_file") lines) and stdout ($(wc -l < "$stdout_file") lines)"
elif [ "$loose" = 1 ]; then
  :
elif [ -f "$case_dir/stderr.txt" ]; then
  if ! cmp -s "$case_dir/stderr.txt" "$stderr_file"; then
    fail "stderr differs from stderr.txt:
$(diff -u --label expected --label actual "$case_dir/stderr.txt" "$stderr_file" | head -40)"
  fi
else
  fail "no stderr.txt yet: review the output below and accept it with --accept"
fi
if [ "$accept" != 1 ] && [ "$loose" != 1 ] && [ -f "$case_dir/stdout.txt" ] && ! cmp -s "$case_dir/stdout.txt" "$stdout_file"; then
  fail "stdout differs from stdout.txt:
$(diff -u --label expected --label actual "$case_dir/stdout.txt" "$stdout_file" | head -20)"
fi

after=$(manifest)
if [ "$before" != "$after" ]; then
  fail "the work folder (export, rules, outside OUT) changed:
$(diff <(echo "$before") <(echo "$after") | head -20)"
fi

# No partial or temporary output: a refusal leaves no OUT (the manifest check above also catches
# any stray file or folder next to it); a translation leaves no temporary names inside OUT.
if [ "$outcome" = refused ]; then
  if [ "$out_existed" = 0 ] && { [ -e "$work/out" ] || [ -L "$work/out" ]; }; then
    fail "refused, but OUT was created"
  fi
else
  if [ ! -d "$work/out" ]; then
    fail "translated, but OUT is not a folder"
  else
    stray=$(cd "$work/out" && find . -name '*.tmp*' -o -name '.gc2cl-*' -o -name '*~' | head -5)
    [ -z "$stray" ] || fail "temporary files left in OUT: $stray"
    if grep -rqF GC2CL_OUTSIDE_MARKER "$work/out"; then
      fail "content from outside the export reached OUT"
    fi
  fi
fi

for cmd in "${checks[@]}"; do
  if ! (cd "$work" && bash -c "$cmd") >/dev/null 2>&1; then fail "check failed: $cmd"; fi
done

if [ ${#failures[@]} -eq 0 ]; then
  echo "PASS $name (exit $rc)"
  exit 0
fi
echo "FAIL $name: gc2cl $args  (in a copy of $case_dir/files)"
for f in "${failures[@]}"; do echo "  - $f"; done
echo "  --- stderr (first 30 lines):"
head -30 "$stderr_file" | sed 's/^/  | /'
echo "  --- stdout (first 10 lines):"
head -10 "$stdout_file" | sed 's/^/  | /'
exit 1
