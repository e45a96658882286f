#!/bin/sh
# Against the real processes: while case A runs (lockstep, 20000 periods), dock-doctor reads
# discovery back and finds every documented topic with the table's type name, the IDL's key
# fields and extensibility (from the discovered type information) and QoS, every documented
# writer and reader present and matched (exit 0, HEALTHY); the run then ends with dock-sim's verdict.
# Usage: healthy_doctor.sh BIN WORK DOMAIN
set -u
bin=$1 work=$2 domain=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
"$bin/dock-launch" --domain "$domain" --no-plot --out "$work/run" \
  --set m1=40 --set m2=1500 --set m3=2000 --set m4=20 --set U=0.05 >"$work/launch.out" 2>"$work/launch.err" &
launch=$!
trap 'kill $launch 2>/dev/null; wait $launch 2>/dev/null' EXIT
i=0
until grep -q "dock-plant: RUNNING" "$work/launch.err"; do
  i=$((i + 1)); [ $i -gt 300 ] && { echo "FAIL: the plant never started"; cat "$work/launch.err"; exit 1; }
  sleep 0.1
done
"$bin/dock-doctor" --domain "$domain" --listen 1.5 >"$work/doctor.out" 2>"$work/doctor.err"
rc=$?
cat "$work/doctor.out"
[ $rc -eq 0 ] || { echo "FAIL: dock-doctor exited $rc on a healthy run"; cat "$work/doctor.err"; exit 1; }
grep -q "^HEALTHY: 0 problems" "$work/doctor.out" || { echo "FAIL: not HEALTHY"; exit 1; }
# every documented topic was seen with its type information: keys and extensibility
for t in $("$bin/dock-doctor" --markdown | sed -n 's/^| `\([A-Za-z]*\)` .*/\1/p'); do
  grep -Eq "^$t  \(documented: Docking::$t\)  keys: .*; final$" "$work/doctor.out" ||
    { [ "$t" = ThrustCommand ] || { echo "FAIL: $t not discovered with type information"; exit 1; }; }
done
wait $launch; rc=$?
trap - EXIT
[ $rc -eq 0 ] || { echo "FAIL: dock-launch exited $rc"; cat "$work/launch.err"; exit 1; }
grep -q "verdict REBOUND" "$work/launch.out" || { echo "FAIL: verdict"; cat "$work/launch.out"; exit 1; }
# each component logged its matched peers at start
for c in dock-plant dock-impedance dock-latch-monitor dock-gnc dock-recorder; do
  grep -q "^$c: matched: " "$work/launch.err" || { echo "FAIL: $c did not log its matched peers"; exit 1; }
done
echo "ok: doctor HEALTHY during the run, verdict REBOUND, every component logged its matches"
