#!/bin/sh
# dock-doctor lists the docking's faults: during a real-time run it says "faults (0 active)" and
# HEALTHY; with the controller stopped (SIGSTOP) longer than its lease, once the latch monitor has
# raised COMMAND_LOST, it lists it ACTIVE as a problem and exits 1; after SIGCONT the run goes on.
# Judged from the doctor's output against the monitor's own FaultReport (its log line), not the
# doctor's word alone. Usage: doctor_faults.sh BIN WORK DOMAIN
set -u
bin=$1 work=$2 domain=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; cat "$work/doctor2.out" 2>/dev/null; grep -v "deadline\|note:" "$work/launch.err" | tail -n 15; exit 1; }
"$bin/dock-launch" --domain "$domain" --no-plot --time realtime --set x3_0=8 --set T=10 --out "$work/run" \
  >"$work/launch.out" 2>"$work/launch.err" &
launch=$!
imp=""
trap 'kill -CONT $imp 2>/dev/null; kill $launch 2>/dev/null; wait $launch 2>/dev/null' EXIT
i=0
until grep -q "dock-plant: RUNNING" "$work/launch.err" && [ -f "$work/run/launch.pids" ]; do
  i=$((i + 1)); [ $i -gt 300 ] && fail "the plant never started"
  sleep 0.1
done
"$bin/dock-doctor" --domain "$domain" --time realtime --listen 1 >"$work/doctor1.out" 2>"$work/doctor1.err"
rc=$?
[ $rc -eq 0 ] || { cp "$work/doctor1.out" "$work/doctor2.out"; fail "dock-doctor exited $rc on a healthy run"; }
grep -q "^faults (0 active):" "$work/doctor1.out" || { cp "$work/doctor1.out" "$work/doctor2.out"; fail "no fault list, or a fault on a healthy run"; }
imp=$(sed -n 's/^dock-impedance \([0-9]*\)$/\1/p' "$work/run/launch.pids")
[ -n "$imp" ] || fail "no controller pid"
kill -STOP "$imp"
i=0
until grep -q "^dock-latch-monitor: FAULT COMMAND_LOST raised" "$work/launch.err"; do
  i=$((i + 1)); [ $i -gt 50 ] && fail "the monitor never raised COMMAND_LOST (its premise)"
  sleep 0.05
done
"$bin/dock-doctor" --domain "$domain" --time realtime --listen 1 >"$work/doctor2.out" 2>"$work/doctor2.err"
rc=$?
kill -CONT "$imp"
[ $rc -eq 1 ] || fail "dock-doctor exited $rc with a fault active (expected 1)"
grep -Eq "^  COMMAND_LOST ACTIVE: dock-impedance, reported by dock-latch-monitor at step [0-9]+" "$work/doctor2.out" ||
  fail "the doctor did not list COMMAND_LOST active"
grep -q "^PROBLEM: COMMAND_LOST is active" "$work/doctor2.out" || fail "the active fault is not a problem"
grep -q "^UNHEALTHY" "$work/doctor2.out" || fail "not UNHEALTHY with a fault active"
wait $launch
trap - EXIT
grep "COMMAND_LOST" "$work/doctor2.out" | head -n 2
echo "ok: no fault on the healthy run; COMMAND_LOST listed active (exit 1) while the controller was stopped"
