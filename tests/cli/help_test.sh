#!/usr/bin/env bash
# The command line's own surface: every subcommand's --help (exit 0, its own options), `gc2cl help
# COMMAND` printing the same, typed-option errors naming the option and the allowed values (exit 1),
# and the bash/zsh completions and man page the build generated naming every subcommand.
#   tests/cli/help_test.sh GC2CL SOURCE_ROOT DOCS_DIR
set -uo pipefail
gc2cl=$(realpath "${1:?usage: help_test.sh GC2CL SOURCE_ROOT DOCS_DIR}")
root=$(realpath "${2:?usage: help_test.sh GC2CL SOURCE_ROOT DOCS_DIR}")
docs=${3:?usage: help_test.sh GC2CL SOURCE_ROOT DOCS_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

commands="translate scan diff review verify rules cache doctor help"
# One option each command has and the others (mostly) lack: its help is its own.
declare -A own=([translate]=--jobs [scan]=--strict [diff]=--annotate [review]=--verify-report
                [verify]=--runs [rules]=--extra-rules [cache]=info [doctor]=--json [help]=COMMAND)

"$gc2cl" --help >"$work/root.out" 2>&1 || fail "gc2cl --help: exit $?"
for c in $commands; do
  grep -q "^  $c " "$work/root.out" || fail "gc2cl --help does not list $c"
  "$gc2cl" "$c" --help >"$work/$c.out" 2>"$work/$c.err"; rc=$?
  [ $rc -eq 0 ] || fail "$c --help: exit $rc"
  [ -s "$work/$c.err" ] && fail "$c --help wrote to stderr: $(head -2 "$work/$c.err")"
  grep -q "^Usage: gc2cl $c " "$work/$c.out" || fail "$c --help: no 'Usage: gc2cl $c' line"
  grep -q -- "${own[$c]}" "$work/$c.out" || fail "$c --help does not show ${own[$c]}"
  grep -q "unknown option" "$work/$c.out" && fail "$c --help says unknown option"
  pass "$c --help"
done
# Options of one command are not in another's help.
grep -q -- "--jobs" "$work/scan.out" && fail "scan --help shows translate's --jobs"
grep -q -- "--annotate" "$work/translate.out" && fail "translate --help shows diff's --annotate"
for o in -o --ruleset --extra-rules --target --report --diff --sarif --strict --dry-run --force --check \
         --no-check --device -j,--jobs -q,--quiet -v,--verbose --progress; do
  grep -q -- " $o" "$work/translate.out" || fail "translate --help lacks $o"
done
for o in --entry --seed --runs --accuracy --ulp --rtol -o --inputs --report --timeout --include \
         --sanitize --budget --device --progress; do
  grep -q -- " $o" "$work/verify.out" || fail "verify --help lacks $o"
done
pass "translate and verify --help list every option"

"$gc2cl" help translate >"$work/help-translate.out" 2>&1; rc=$?
[ $rc -eq 0 ] && cmp -s "$work/help-translate.out" "$work/translate.out" && pass "gc2cl help translate = translate --help" ||
  { fail "gc2cl help translate (exit $rc) differs from translate --help"; diff "$work/translate.out" "$work/help-translate.out" | head; }
"$gc2cl" help >"$work/help.out" 2>&1 && cmp -s "$work/help.out" "$work/root.out" && pass "gc2cl help = gc2cl --help" ||
  fail "gc2cl help differs from gc2cl --help"
"$gc2cl" help frobnicate >/dev/null 2>"$work/e"; rc=$?
[ $rc -eq 1 ] && grep -q "unknown command 'frobnicate'" "$work/e" && pass "help of an unknown command: exit 1" ||
  fail "help frobnicate: exit $rc, $(cat "$work/e")"

# expect_usage NAME WANT... -- COMMAND: exit 1, and stderr holds each WANT.
expect_usage() {
  local name=$1; shift
  local wants=()
  while [ "$1" != -- ]; do wants+=("$1"); shift; done; shift
  "$@" >"$work/u.out" 2>"$work/u.err"; local rc=$?
  [ $rc -eq 1 ] || { fail "$name: exit $rc, expected 1"; sed 's/^/  | /' "$work/u.err"; return; }
  for w in "${wants[@]}"; do
    grep -qF -- "$w" "$work/u.err" || { fail "$name: stderr lacks '$w':"; sed 's/^/  | /' "$work/u.err"; return; }
  done
  [ -s "$work/u.out" ] && { fail "$name: printed on stdout"; return; }
  pass "$name"
}
exp=$root/tests/cli/data/small_export
expect_usage "--jobs x names the option and its range" "--jobs" "from 0 to 9999" "not 'x'" -- \
  "$gc2cl" translate "$exp" -o "$work/o" --jobs x
expect_usage "--jobs 10000 is out of range" "--jobs" "from 0 to 9999" -- "$gc2cl" translate "$exp" -o "$work/o" -j 10000
expect_usage "--runs 0" "--runs" "from 1 to 1000" -- "$gc2cl" verify "$exp" --runs 0
expect_usage "--rtol 2" "--rtol" "(0, 1)" -- "$gc2cl" verify "$exp" --rtol 2
expect_usage "--timeout abc" "--timeout" "from 1 to 86400" -- "$gc2cl" verify "$exp" --timeout abc
expect_usage "--ulp with --rtol" "--ulp excludes --rtol" -- "$gc2cl" verify "$exp" --ulp 1 --rtol 0.1
expect_usage "--check with --no-check" "--check excludes --no-check" -- "$gc2cl" translate "$exp" -o "$work/o" --check --no-check
expect_usage "--quiet with --progress" "excludes" "--progress" -- "$gc2cl" translate "$exp" -o "$work/o" -q --progress
expect_usage "unknown option" "unknown option '--bogus'" "gc2cl help translate" -- "$gc2cl" translate "$exp" -o "$work/o" --bogus
expect_usage "a value missing" "-o" -- "$gc2cl" translate "$exp" -o
expect_usage "unknown cache action" "unknown cache action 'purge'" "info, prune, clear" -- "$gc2cl" cache purge
[ ! -e "$work/o" ] && pass "no usage error wrote an out-dir" || fail "a usage error wrote $work/o"
# An EXPORT named like a command is still an EXPORT, not a second command.
mkdir -p "$work/cwd" && cp -r "$exp" "$work/cwd/scan"
(cd "$work/cwd" && "$gc2cl" translate scan -o out --no-check >/dev/null 2>&1) && [ -f "$work/cwd/out/gc2cl-report.json" ] &&
  pass "an export folder named 'scan' translates" || fail "translate scan -o out did not translate the folder 'scan'"

# Completions and man page: the build's files, and what the binary prints now, name every command.
for kind in "bash-completion/gc2cl:__completion bash" "zsh/_gc2cl:__completion zsh" "man/gc2cl.1:__man"; do
  file=$docs/${kind%%:*}
  read -r -a args <<< "${kind#*:}"
  [ -s "$file" ] || { fail "the build did not write $file"; continue; }
  "$gc2cl" "${args[@]}" >"$work/now" 2>"$work/now.err" || fail "gc2cl ${args[*]}: exit $?"
  cmp -s "$file" "$work/now" || fail "$file differs from 'gc2cl ${args[*]}' (stale build?)"
  for c in $commands; do
    grep -qw -- "$c" "$file" || fail "$file does not name $c"
  done
  grep -q "__completion\|__man" "$work/now" && fail "$file names the hidden commands"
  pass "$file names every command"
done
bash -n "$docs/bash-completion/gc2cl" && pass "bash completion parses" || fail "bash completion does not parse"
# The bash completion at work: commands after 'gc2cl', translate's options after '--j'.
complete_words() {  # complete_words WORD...: what the completion offers for the last word (into a file:
  # under pipefail, grep -q closing a pipe early would fail the writer)
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _gc2cl; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$docs/bash-completion/gc2cl" "$@" >"$work/offered"
}
offers() { grep -qx -- "$1" "$work/offered"; }
complete_words gc2cl ""; offers doctor && pass "bash completes the command doctor" || fail "bash does not complete doctor"
complete_words gc2cl translate --j; offers --jobs && pass "bash completes translate --jobs" || fail "bash does not complete --jobs"
complete_words gc2cl translate x --target ""; offers pocl-cpu && pass "bash completes --target pocl-cpu" ||
  fail "bash does not complete --target profile names"
complete_words gc2cl cache ""; offers prune && pass "bash completes cache prune" || fail "bash does not complete cache actions"
if command -v zsh >/dev/null; then
  zsh -n "$docs/zsh/_gc2cl" && pass "zsh completion parses" || fail "zsh completion does not parse"
fi
grep -q '^\.TH GC2CL 1' "$docs/man/gc2cl.1" || fail "gc2cl.1 has no .TH header"
grep -q '^\.SS "gc2cl translate EXPORT"' "$docs/man/gc2cl.1" || fail "gc2cl.1 has no translate section"
grep -q 'jobs' "$docs/man/gc2cl.1" || fail "gc2cl.1 does not describe --jobs"
if command -v groff >/dev/null; then
  groff -man -Tutf8 -ww -z "$docs/man/gc2cl.1" 2>"$work/groff.err"
  [ -s "$work/groff.err" ] && fail "groff warns: $(head -3 "$work/groff.err")" || pass "gc2cl.1 formats without warnings"
fi

if [ "$failures" -gt 0 ]; then echo "help_test: $failures failure(s)"; exit 1; fi
echo "PASS help_test"
