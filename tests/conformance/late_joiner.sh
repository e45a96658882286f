#!/bin/sh
# Durability and history against the real processes: dock-late-joiner joins case A 1 s into the
# run and must get, per instance, the documented history of each TRANSIENT_LOCAL topic (the
# scenario, the plan, the latest LatchStatus, each component's latest health) and nothing
# written before it joined on a VOLATILE topic; the run is not disturbed.
# Usage: late_joiner.sh BIN TBIN WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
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
sleep 1
"$tbin/dock-late-joiner" --domain "$domain" --listen 1.5 --optional ThrustCommand --optional FaultReport >"$work/late.out" 2>&1
rc=$?
cat "$work/late.out"
wait $launch; lrc=$?
trap - EXIT
[ $lrc -eq 0 ] || { echo "FAIL: dock-launch exited $lrc"; cat "$work/launch.err"; exit 1; }
grep -q "verdict REBOUND" "$work/launch.out" || { echo "FAIL: verdict"; exit 1; }
if [ "$(grep -c 'dock-plant: RUNNING' "$work/launch.err")" -ne 1 ]; then echo "FAIL: plant log"; exit 1; fi
[ $rc -eq 0 ] || { echo "FAIL: the late joiner saw durability or history not as documented"; exit 1; }
echo "ok: late joiner got what the table promises and nothing more"
