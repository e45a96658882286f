#!/bin/sh
# A full dock-sim run of case F (trajectory.csv, summary.json) under valgrind's memcheck: any
# invalid access, use of an uninitialised value, or leak (definite, indirect, possible) fails it.
# Usage: valgrind_sim.sh DOCK_SIM SCENARIO WORK
set -u
sim=$1 scenario=$2 work=$3
command -v valgrind >/dev/null || { echo "FAIL: valgrind is not installed (scripts/packages/security.txt)"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible \
  --show-leak-kinds=definite,indirect,possible --track-origins=yes --log-file="$work/valgrind.log" \
  "$sim" --scenario "$scenario" --out "$work/out" --json >"$work/stdout" 2>"$work/stderr"
rc=$?
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|in use at exit" "$work/valgrind.log"
[ $rc -eq 0 ] || { echo "FAIL: dock-sim under valgrind exited $rc"; head -60 "$work/valgrind.log"; cat "$work/stderr"; exit 1; }
grep -q "ERROR SUMMARY: 0 errors" "$work/valgrind.log" || { echo "FAIL: valgrind reports errors"; exit 1; }
grep -qE '"verdict":[[:space:]]*"LATCHED_MULTIPLE_IMPACTS"' "$work/stdout" "$work/out/summary.json" ||
  { echo "FAIL: not case F's verdict"; head -c 600 "$work/stdout"; exit 1; }
[ -s "$work/out/trajectory.csv" ] || { echo "FAIL: no trajectory"; exit 1; }
echo "ok: case F under valgrind: 0 errors, no leak, verdict LATCHED_MULTIPLE_IMPACTS"
