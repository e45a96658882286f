#!/bin/sh
# Run a command and check how it ended: its exit status and what it wrote to stderr.
#
# Usage: expect_exit.sh [--stderr-lines N] [--stdout-regex RE] CODE STDERR_REGEX COMMAND [ARG]...
#
#   CODE            the exit status the command must return (0-255)
#   STDERR_REGEX    an extended regular expression (grep -E) stderr must match; "" accepts anything
#   --stderr-lines N  stderr must also have exactly N lines (e.g. 1 for "one line of diagnostic")
#   --stdout-regex RE stdout must also match RE
#
# Exits 0 if every check holds, 1 (printing what it saw) if one does not, 2 on bad usage.
# Meant for CTest: add_test(NAME x COMMAND sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh 2 "m1" $<TARGET_FILE:prog> --set m1=-5)

usage() {
  echo "usage: expect_exit.sh [--stderr-lines N] [--stdout-regex RE] CODE STDERR_REGEX COMMAND [ARG]..." >&2
  exit 2
}

lines=""
stdout_re=""
while [ $# -gt 0 ]; do
  case "$1" in
    --stderr-lines) [ $# -ge 2 ] || usage; lines=$2; shift 2 ;;
    --stdout-regex) [ $# -ge 2 ] || usage; stdout_re=$2; shift 2 ;;
    --) shift; break ;;
    -*) echo "expect_exit.sh: unknown option '$1'" >&2; usage ;;
    *) break ;;
  esac
done
[ $# -ge 3 ] || usage
expected=$1
stderr_re=$2
shift 2
case "$expected" in ''|*[!0-9]*) echo "expect_exit.sh: CODE '$expected' is not a number" >&2; usage ;; esac
case "$lines" in *[!0-9]*) echo "expect_exit.sh: --stderr-lines '$lines' is not a number" >&2; usage ;; esac

tmp=$(mktemp -d "${TMPDIR:-/tmp}/expect_exit.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM

"$@" >"$tmp/out" 2>"$tmp/err"
status=$?

ok=1
if [ "$status" -ne "$expected" ]; then
  echo "FAIL: exit status $status, expected $expected" >&2
  ok=0
fi
if [ -n "$stderr_re" ] && ! grep -Eq -- "$stderr_re" "$tmp/err"; then
  echo "FAIL: stderr does not match /$stderr_re/" >&2
  ok=0
fi
if [ -n "$lines" ]; then
  n=$(wc -l <"$tmp/err" | tr -d ' ')
  if [ "$n" -ne "$lines" ]; then
    echo "FAIL: stderr has $n lines, expected $lines" >&2
    ok=0
  fi
fi
if [ -n "$stdout_re" ] && ! grep -Eq -- "$stdout_re" "$tmp/out"; then
  echo "FAIL: stdout does not match /$stdout_re/" >&2
  ok=0
fi

if [ "$ok" -eq 0 ]; then
  echo "command:" "$@" >&2
  echo "--- stderr ---" >&2
  cat "$tmp/err" >&2
  echo "--- stdout (first 20 lines) ---" >&2
  head -n 20 "$tmp/out" >&2
  exit 1
fi
echo "ok: exit $status, stderr: $(head -c 300 "$tmp/err")"
exit 0
