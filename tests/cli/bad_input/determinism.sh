#!/usr/bin/env bash
# Determinism: the same input gives byte-identical output (every file, the report included) across
#   - two runs (one second apart, with a different TZ, locale, HOME and umask: a stand-in for
#     "another machine"),
#   - two out-dir paths of different depth and two working folders,
#   - --jobs 1 and --jobs 3;
# no emitted file holds an absolute path of the run or a date/time the input does not hold;
# and translating gc2cl's own output is refused (E023, exit 2), also from a copy moved elsewhere.
# Inputs: the small bad-input export with its ruleset, and frenet_case/gpucoder_export with the
# built-in ruleset.
# Usage: determinism.sh --gc2cl PATH --source-root DIR
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
gc2cl="" root=""
while [ $# -gt 0 ]; do
  case "$1" in
    --gc2cl) gc2cl=$2; shift 2 ;;
    --source-root) root=$2; shift 2 ;;
    *) echo "usage: determinism.sh --gc2cl PATH --source-root DIR" >&2; exit 2 ;;
  esac
done
[ -n "$gc2cl" ] && [ -n "$root" ] || { echo "usage: determinism.sh --gc2cl PATH --source-root DIR" >&2; exit 2; }
gc2cl=$(cd "$(dirname "$gc2cl")" && pwd)/$(basename "$gc2cl")
root=$(cd "$root" && pwd)

tmp=$(mktemp -d "${TMPDIR:-/tmp}/gc2cl-determinism.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL determinism: $*"; failures=$((failures + 1)); }

# run NAME CWD OUT [extra args...]: one translation, stderr kept; fails the test on a non-0/3 exit.
run() {
  local name=$1 cwd=$2 out=$3; shift 3
  mkdir -p "$cwd"
  (cd "$cwd" && "$gc2cl" translate "$export_dir" -o "$out" "${ruleset_args[@]}" "$@") \
    > "$tmp/$name.stdout" 2> "$tmp/$name.stderr"
  local rc=$?
  if [ "$rc" != 0 ] && [ "$rc" != 3 ]; then
    fail "$label: run '$name' exited $rc"; sed 's/^/  | /' "$tmp/$name.stderr" | head -20
    return 1
  fi
}

same_tree() {  # same_tree A B WHAT: file list and every byte equal
  if ! diff -r "$1" "$2" > "$tmp/diff.txt" 2>&1; then
    fail "$label: $3 differ:"; head -20 "$tmp/diff.txt" | sed 's/^/  | /'
    return 1
  fi
}

check_inputs() {
  label=$1 export_dir=$2; shift 2
  ruleset_args=("$@")
  local base="$tmp/$label"
  mkdir -p "$base"
  run a "$base/cwd1" "$base/a/out" || return
  sleep 1
  (umask 077; export TZ=Pacific/Kiritimati LANG=C LC_ALL=C HOME="$base/home"
   run b "$base/cwd2/x/y" "$base/deeper/path/to/b/out") || { fail "$label: second run failed"; return; }
  same_tree "$base/a/out" "$base/deeper/path/to/b/out" "outputs of two runs in two out-dirs"
  cmp -s "$tmp/a.stderr" <(sed "s#$base/deeper/path/to/b/out#$base/a/out#g" "$tmp/b.stderr") ||
    echo "note: $label: stderr differs between runs only by paths it names (allowed)"
  run j1 "$base/cwd1" "$base/j1/out" --jobs 1 && run j3 "$base/cwd1" "$base/j3/out" --jobs 3 &&
    same_tree "$base/j1/out" "$base/j3/out" "outputs of --jobs 1 and --jobs 3" &&
    same_tree "$base/a/out" "$base/j1/out" "outputs with and without --jobs" ||
    fail "$label: --jobs runs failed or differ"
  # No absolute path of this run in any emitted file: the temp folder, the cwd, the export, the
  # source checkout (build files may name helper_runtime relative to a configured variable instead).
  for needle in "$tmp" "$export_dir" "$HOME"; do
    if grep -rlF -- "$needle" "$base/a/out" > "$tmp/abs.txt"; then
      fail "$label: emitted files hold the absolute path '$needle':"; sed 's/^/  | /' "$tmp/abs.txt"
    fi
  done
  if grep -rlF -- "$root" "$base/a/out" > "$tmp/abs.txt"; then
    echo "note: $label: files naming the source checkout (allowed only in build files):"
    sed 's/^/  | /' "$tmp/abs.txt"
    if grep -lF -- "$root" "$base/a/out/gc2cl-report.json" >/dev/null 2>&1; then
      fail "$label: the report names the absolute source checkout path"
    fi
  fi
  # Dates and times: any YYYY-MM-DD or HH:MM:SS in the output must already be in the input.
  local re='[0-9]{4}-[0-9]{2}-[0-9]{2}|[0-9]{2}:[0-9]{2}:[0-9]{2}'
  grep -rhoE "$re" "$base/a/out" | sort -u > "$tmp/out-times.txt"
  grep -rhoE "$re" "$export_dir" | sort -u > "$tmp/in-times.txt"
  local extra
  extra=$(comm -23 "$tmp/out-times.txt" "$tmp/in-times.txt")
  [ -z "$extra" ] || fail "$label: emitted files hold dates/times not in the input: $extra"

  # Own output is refused, from where it was written and from a copy elsewhere.
  mkdir -p "$base/moved"
  cp -R "$base/a/out" "$base/moved/export-copy"
  for own in "$base/a/out" "$base/moved/export-copy"; do
    (cd "$base" && "$gc2cl" translate "$own" -o "$base/own-out" "${ruleset_args[@]}") \
      > "$tmp/own.stdout" 2> "$tmp/own.stderr"
    local rc=$?
    if [ "$rc" != 2 ] || ! grep -q 'error\[GC2CL-E023\]' "$tmp/own.stderr"; then
      fail "$label: translating gc2cl output ($own) gave exit $rc, expected 2 with GC2CL-E023"
      sed 's/^/  | /' "$tmp/own.stderr" | head -10
    fi
    [ ! -e "$base/own-out" ] || fail "$label: refusing own output still created $base/own-out"
  done
  echo "checked determinism: $label"
}

cp -R "$here/ruleset" "$tmp/ruleset"
cp -R "$here/targets" "$tmp/targets"
check_inputs small "$here/export_ok" --ruleset "$tmp/ruleset"
check_inputs frenet "$root/frenet_case/gpucoder_export"

if [ "$failures" -gt 0 ]; then echo "determinism: $failures failure(s)"; exit 1; fi
echo "PASS determinism"
