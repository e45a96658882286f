#!/bin/sh
# SIGINT during a long map: exit 130, the finished rows are in map.csv and map.json says interrupted.
set -u
prog=$1
work=$2
rm -rf "$work"
"$prog" map --x U=0.3:1.5:200 --y k_f=50:3000:200 --threads 2 --quiet --out "$work" >/dev/null 2>"$work.err" &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || { echo "FAIL: exit $rc, expected 130"; cat "$work.err"; exit 1; }
rows=$(($(wc -l <"$work/map.csv") - 1))
[ "$rows" -gt 0 ] && [ "$rows" -lt 40000 ] || { echo "FAIL: $rows rows kept"; exit 1; }
grep -q '"interrupted":	true' "$work/map.json" || { echo "FAIL: map.json does not say interrupted"; exit 1; }
ls "$work" | grep -q '\.tmp$' && { echo "FAIL: a temporary file was left"; exit 1; }
echo "ok: interrupted after $rows of 40000 rows, exit 130"
