#!/bin/sh
# Run two commands that write the same study and check their files are byte-identical.
#
# Usage: check_identical.sh WORK "FILE..." -- COMMAND_A [ARG]... -- COMMAND_B [ARG]...
# Each command gets "--out WORK/a" (resp. WORK/b) appended. Exit 0 if every FILE is identical,
# 1 if one differs or a command fails, 77 (CTest's skip) if a command is "SKIP:reason".
set -u
[ $# -ge 5 ] || { echo "usage: check_identical.sh WORK FILES -- CMD_A... -- CMD_B..." >&2; exit 2; }
work=$1
files=$2
shift 2
[ "$1" = "--" ] || { echo "check_identical.sh: expected --" >&2; exit 2; }
shift
a=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do a="$a '$1'"; shift; done
[ $# -gt 0 ] || { echo "check_identical.sh: expected a second --" >&2; exit 2; }
shift
b=""
for x in "$@"; do b="$b '$x'"; done
case "$a$b" in *"'SKIP:"*) echo "$a$b" | sed "s/.*'SKIP:\([^']*\)'.*/SKIPPED: \1/"; exit 77 ;; esac
rm -rf "$work/a" "$work/b"
mkdir -p "$work"
eval "$a --out '$work/a' --quiet" >"$work/a.log" 2>&1 || { echo "FAIL: command A: $a"; cat "$work/a.log"; exit 1; }
eval "$b --out '$work/b' --quiet" >"$work/b.log" 2>&1 || { echo "FAIL: command B: $b"; cat "$work/b.log"; exit 1; }
status=0
for f in $files; do
  if cmp -s "$work/a/$f" "$work/b/$f"; then
    echo "identical: $f ($(wc -c <"$work/a/$f") bytes)"
  else
    echo "FAIL: $f differs between A and B"
    status=1
  fi
done
exit $status
