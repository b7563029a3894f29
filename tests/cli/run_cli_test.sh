#!/usr/bin/env bash
# Runs one command of the flapsim CLI and checks its exit status and messages.
#
# Usage: run_cli_test.sh STATUS STDERR_REGEX [OPTION]... -- COMMAND [ARG]...
#
#   STATUS        expected exit status: a number, or "nonzero"
#   STDERR_REGEX  extended regex (grep -E) some line of stderr must match;
#                 "^$" means stderr must be empty
#   --stdout RE   some line of stdout must match RE (may be repeated)
#   --pre SH      shell code run before COMMAND; it must succeed (may be repeated)
#   --check SH    shell code run after COMMAND; it must succeed (may be repeated)
#
# Every test runs in a fresh directory from mktemp -d (also the working directory), removed at
# the end; the text @TMP@ in COMMAND, its arguments and the shell code is replaced by its path.
# On failure the script prints what differed, the command, its stdout and stderr, and exits 1.
set -u

usage() { echo "usage: $0 STATUS STDERR_REGEX [--stdout RE] [--pre SH] [--check SH] -- CMD..." >&2; exit 2; }
[ $# -ge 3 ] || usage
expected_status=$1
stderr_re=$2
shift 2
stdout_res=()
pres=()
checks=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  [ $# -ge 2 ] || usage
  case $1 in
    --stdout) stdout_res+=("$2") ;;
    --pre) pres+=("$2") ;;
    --check) checks+=("$2") ;;
    *) usage ;;
  esac
  shift 2
done
[ "${1:-}" = "--" ] || usage
shift
[ $# -ge 1 ] || usage
case $expected_status in
  nonzero | [0-9] | [0-9][0-9] | [0-9][0-9][0-9]) ;;
  *) usage ;;
esac

T=$(mktemp -d "${TMPDIR:-/tmp}/flapsim_cli.XXXXXX") || exit 2
trap 'rm -rf "$T"' EXIT
export T
cd "$T" || exit 2

cmd=()
for a in "$@"; do cmd+=("${a//@TMP@/$T}"); done

failures=()
fail() { failures+=("$1"); }

for p in "${pres[@]+"${pres[@]}"}"; do
  p=${p//@TMP@/$T}
  if ! bash -c "$p" >"$T/.pre.out" 2>&1; then
    echo "FAIL: setup step failed: $p" >&2
    cat "$T/.pre.out" >&2
    exit 1
  fi
done

"${cmd[@]}" >"$T/.stdout" 2>"$T/.stderr"
status=$?

if [ "$expected_status" = nonzero ]; then
  [ "$status" -ne 0 ] || fail "exit status 0, expected non-zero"
else
  [ "$status" -eq "$expected_status" ] || fail "exit status $status, expected $expected_status"
fi
# A crash (signal) is never an acceptable way to fail.
[ "$status" -lt 128 ] || fail "exit status $status: killed by signal $((status - 128))"

if [ "$stderr_re" = '^$' ]; then
  [ ! -s "$T/.stderr" ] || fail "stderr is not empty"
elif ! grep -Eq -- "$stderr_re" "$T/.stderr"; then
  fail "stderr does not match /$stderr_re/"
fi
for re in "${stdout_res[@]+"${stdout_res[@]}"}"; do
  grep -Eq -- "$re" "$T/.stdout" || fail "stdout does not match /$re/"
done
for c in "${checks[@]+"${checks[@]}"}"; do
  c=${c//@TMP@/$T}
  bash -c "$c" >"$T/.check.out" 2>&1 || fail "check failed: $c $(cat "$T/.check.out")"
done

if [ ${#failures[@]} -gt 0 ]; then
  {
    for f in "${failures[@]}"; do echo "FAIL: $f"; done
    printf 'command:'
    printf ' %q' "${cmd[@]}"
    printf '\n--- stdout ---\n'
    cat "$T/.stdout"
    printf -- '--- stderr ---\n'
    cat "$T/.stderr"
    printf -- '--------------\n'
  } >&2
  exit 1
fi
echo "ok: exit $status"
exit 0
