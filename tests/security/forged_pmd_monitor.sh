#!/bin/sh
# A forged participant message that names dock-plant, sent to dock-latch-monitor mid-run
# (lockstep, loopback). Cyclone 0.10.2 deletes the plant's proxy in the monitor; the plant's next
# SPDP announcement (1 s, the loopback config) rebuilds it, and the plant's durable LatchSensor
# history (TRANSIENT_LOCAL, KEEP_ALL) is delivered again from step 0. The monitor must observe
# each step once: it says so ("already observed, skipped") and the run ends byte-identical to
# dock-sim. (Seen in CI under load as a lapsed lease, before the fix: the monitor refused the
# replayed step 0 as out of order and failed the run.)
# Usage: forged_pmd_monitor.sh BIN TBIN SRC WORK DOMAIN
set -u
BIN=$1 TBIN=$2 SRC=$3 WORK=$4 DOMAIN=$5
CFG="$SRC/deploy/cyclonedds-loopback.xml"
SCN="--set x3_0=15 --set T=35"
fail() { echo "FAIL: $*"; grep -v "note: deadline" "$WORK/launch.err" 2>/dev/null | tail -n 15; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
grep -q 'NetworkInterface name="lo"' "$CFG" || fail "$CFG is not loopback-only"
"$BIN/dock-sim" $SCN --out "$WORK/sim" >/dev/null 2>&1 || fail "dock-sim"
timeout -k 5 100 "$BIN/dock-launch" --domain "$DOMAIN" --no-plot --timeout 80 --startup-timeout 20 --dds-config "$CFG" \
  --time lockstep $SCN --out "$WORK/out" >"$WORK/launch.out" 2>"$WORK/launch.err" &
pid=$!
plant="" mon="" i=0
while [ $i -lt 20 ] && { [ -z "$plant" ] || [ -z "$mon" ]; }; do
  timeout 20 "$BIN/dock-doctor" --domain "$DOMAIN" --dds-config "$CFG" --listen 0.5 >"$WORK/doctor.txt" 2>&1
  plant=$(awk '$1 == "dock-plant" { print $2 }' "$WORK/doctor.txt")
  mon=$(awk '$1 == "dock-latch-monitor" { print $2 }' "$WORK/doctor.txt")
  i=$((i + 1))
done
[ -n "$plant" ] && [ -n "$mon" ] || { kill "$pid"; fail "dock-doctor did not list the plant and the monitor"; }
i=0
while [ $i -lt 300 ] && ! grep -q "^dock-plant: RUNNING" "$WORK/launch.err"; do sleep 0.1; i=$((i + 1)); done
sleep 2
"$TBIN/dock-forge-pmd" --domain "$DOMAIN" --src "$plant" --dst "$mon" >"$WORK/forge.txt" 2>&1 || { kill "$pid"; fail "forge: $(cat "$WORK/forge.txt")"; }
wait "$pid"
rc=$?
grep -q "^dock-latch-monitor: dock-plant vanished" "$WORK/launch.err" || fail "the monitor never lost the plant: the forgery did not act"
grep -q "^dock-latch-monitor: note: LatchSensor of step [0-9]* again .*already observed, skipped" "$WORK/launch.err" ||
  fail "the monitor did not say it skipped the replayed history"
[ $rc -eq 0 ] || fail "dock-launch exited $rc"
cmp "$WORK/sim/trajectory.csv" "$WORK/out/trajectory.csv" || fail "the run differs from dock-sim's"
echo "ok: the monitor lost the plant to a forged message, got its history again, observed each step once;" \
     "trajectory byte-identical to dock-sim"
