#!/bin/sh
# Two default dock-launch runs started together on one host (issue 10): each claims its own
# domain, both complete byte-identical to dock-sim and record no gap (recording.json, from
# outside the processes); a run asking for a domain another run holds is refused with one line
# naming it.
# Usage: concurrent_runs.sh BIN_DIR WORK
set -u
bin=$1 work=$2
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do echo "---- $f"; tail -n 8 "$f"; done; exit 1; }
"$bin/dock-sim" --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim"
"$bin/dock-launch" --no-plot --out "$work/a" >/dev/null 2>"$work/a.err" &
a=$!
"$bin/dock-launch" --no-plot --out "$work/b" >/dev/null 2>"$work/b.err" &
b=$!
wait $a; ra=$?
wait $b; rb=$?
[ $ra -eq 0 ] && [ $rb -eq 0 ] || fail "the two runs exited $ra and $rb"
da=$(sed -n 's/^dock-launch: domain \([0-9]*\) (the first free one.*/\1/p' "$work/a.err")
db=$(sed -n 's/^dock-launch: domain \([0-9]*\) (the first free one.*/\1/p' "$work/b.err")
[ -n "$da" ] && [ -n "$db" ] && [ "$da" != "$db" ] || fail "the runs did not take two domains ('$da', '$db')"
for r in a b; do
  cmp "$work/sim/trajectory.csv" "$work/$r/trajectory.csv" || fail "run $r differs from dock-sim"
  cmp "$work/sim/summary.json" "$work/$r/summary.json" || fail "run $r: summary.json differs from dock-sim"
  # nothing missing on any topic whose gaps can be seen (recording.json, both of its sections)
  missing=$(python3 -c 'import json, sys
j = json.load(open(sys.argv[1]))
t = list(j["missing_samples"].values()) + list(j["recording_h5"]["topics"].values())
print(sum(x.get("missing", 0) for x in t), sum("missing" in x for x in t))' "$work/$r/recording.json") ||
    fail "run $r: recording.json unreadable"
  [ "${missing%% *}" = 0 ] && [ "${missing#* }" -ge 9 ] || fail "run $r: recording.json reports missing samples ($missing)"
done
# an explicit domain held by another run: refused at start, naming the holder
"$bin/dock-launch" --no-plot --set T=3 --out "$work/holder" >/dev/null 2>"$work/holder.err" &
h=$!
i=0
while ! grep -q "dock-launch: domain" "$work/holder.err" 2>/dev/null && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
dh=$(sed -n 's/^dock-launch: domain \([0-9]*\) .*/\1/p' "$work/holder.err")
"$bin/dock-launch" --no-plot --domain "$dh" --out "$work/second" >/dev/null 2>"$work/second.err"
rs=$?
wait $h
[ $rs -eq 1 ] || fail "a second run on domain $dh exited $rs, expected 1"
grep -q "dock-launch: domain $dh is in use by another run of docking 1 on this host (dock-launch pid $h, $work/holder)" "$work/second.err" ||
  fail "the refusal does not name the other run"
echo "ok: two concurrent runs on domains $da and $db, both identical to dock-sim, no gap; a taken domain is refused"
