#!/bin/sh
# DEADLINE is a diagnostic that works: the plant is stopped (SIGSTOP) for 0.4 s in the middle of
# case A; dock-impedance and dock-latch-monitor report that their sensor topic missed its 10 ms
# deadline, and after SIGCONT the run ends with dock-sim's verdict and trajectory.
# Usage: deadline_miss.sh BIN WORK DOMAIN
set -u
bin=$1 work=$2 domain=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
CASE_A="--set m1=40 --set m2=1500 --set m3=2000 --set m4=20 --set U=0.05"
# shellcheck disable=SC2086
"$bin/dock-sim" $CASE_A --out "$work/sim" >"$work/sim.out" 2>&1 || { echo "FAIL: dock-sim"; exit 1; }
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$domain" --no-plot --out "$work/run" $CASE_A >"$work/launch.out" 2>"$work/launch.err" &
launch=$!
trap 'kill $launch 2>/dev/null; wait $launch 2>/dev/null' EXIT
i=0
until grep -q "dock-plant: RUNNING" "$work/launch.err"; do
  i=$((i + 1)); [ $i -gt 300 ] && { echo "FAIL: the plant never started"; cat "$work/launch.err"; exit 1; }
  sleep 0.1
done
plant=$(sed -n 's/^dock-plant \([0-9]*\)$/\1/p' "$work/run/launch.pids")
[ -n "$plant" ] || { echo "FAIL: no plant pid"; exit 1; }
kill -STOP "$plant"; sleep 0.4; kill -CONT "$plant"
wait $launch; rc=$?
trap - EXIT
grep "deadline missed" "$work/launch.err"
[ $rc -eq 0 ] || { echo "FAIL: dock-launch exited $rc"; cat "$work/launch.err"; exit 1; }
grep -Eq "^dock-impedance: note: deadline missed: no ProbeSensor sample from dock-plant within [0-9]+ ms" "$work/launch.err" ||
  { echo "FAIL: dock-impedance did not report the missed deadline"; cat "$work/launch.err"; exit 1; }
grep -Eq "^dock-latch-monitor: note: deadline missed: no LatchSensor sample" "$work/launch.err" ||
  { echo "FAIL: dock-latch-monitor did not report the missed deadline"; exit 1; }
cmp "$work/sim/trajectory.csv" "$work/run/trajectory.csv" || { echo "FAIL: trajectory differs after the stall"; exit 1; }
echo "ok: missed deadlines reported, trajectory still dock-sim's"
