#!/bin/sh
# Run two commands that write the same study and check their files are byte-identical.
#
# Usage: check_identical.sh [--differ] WORK "FILE..." -- COMMAND_A [ARG]... -- COMMAND_B [ARG]...
# With --differ, every FILE must differ instead (both commands must still succeed): a crash is a
# failure, never an expected difference.
# Each command gets "--out WORK/a" (resp. WORK/b) appended. A JSON file is compared without its
# "command_line" line: the provenance names how each was run, which is what A and B differ in.
# Exit 0 if every FILE is identical,
# 1 if one differs or a command fails, 77 (CTest's skip) if a command is "SKIP:reason".
set -u
differ=0
[ "${1:-}" = "--differ" ] && { differ=1; shift; }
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
same() { # FILE: A's and B's bytes, but for a JSON file's command line
  case $1 in
    *.json) grep -v '^[[:space:]]*"command_line":' "$work/a/$1" >"$work/a.cmp" &&
              grep -v '^[[:space:]]*"command_line":' "$work/b/$1" >"$work/b.cmp" && cmp -s "$work/a.cmp" "$work/b.cmp" ;;
    *) cmp -s "$work/a/$1" "$work/b/$1" ;;
  esac
}
for f in $files; do
  [ -s "$work/a/$f" ] && [ -s "$work/b/$f" ] || { echo "FAIL: $f missing or empty"; status=1; continue; }
  if same "$f"; then
    if [ $differ -eq 1 ]; then echo "FAIL: $f is identical between A and B"; status=1
    else echo "identical: $f ($(wc -c <"$work/a/$f") bytes)"; fi
  else
    if [ $differ -eq 1 ]; then echo "differs: $f"
    else echo "FAIL: $f differs between A and B"; status=1; fi
  fi
done
exit $status
