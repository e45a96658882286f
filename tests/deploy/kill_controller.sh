#!/bin/sh
# Kill the impedance controller (SIGKILL) in the middle of a guided approach, in real time:
#  - the plant commands zero force within one liveliness lease of the last command,
#  - the latch monitor reports FaultReport COMMAND_LOST,
#  - GNC aborts (thrusts away) since contact has not begun; no contact ever happens,
#  - every other process ends by itself, the recorder writes its files.
# Usage: kill_controller.sh SRC BIN WORK DOMAIN LEASE_MS
set -u
# In a network namespace of its own (only lo, gone with its last process): no other run on
# this machine can see or disturb this one, whatever its DDS domain.
if [ -z "${DOCK_OWN_NETNS:-}" ]; then
  export DOCK_OWN_NETNS=1
  exec unshare -n sh "$0" "$@"
fi
ip link set lo up || { echo "FAIL: cannot bring up lo in the test's namespace"; exit 1; }
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 LEASE=$5
. "$SRC/tests/deploy/lib.sh"
trap stop_all EXIT
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
COMMON="--time realtime --startup-timeout 20 --step-timeout 5"
GNC_FLAGS="--set approach=guided --set T=2.5"
PLANT_FLAGS=""
start_stack_loopback
wait_log plant "dock-plant: RUNNING" 20 || die "the plant never started"
sleep 0.8
kill -KILL "$PID_impedance"
echo "killed dock-impedance (pid $PID_impedance) 0.8 s into the run"
wait_exit "$PID_plant" 20 || die "the plant did not end"
[ "$WAIT_RC" -eq 0 ] || die "the plant exited $WAIT_RC"
for c in gnc monitor recorder; do
  wait_exit "$(pid_of $c)" 10 || die "$c did not end"
  [ "$WAIT_RC" -eq 0 ] || die "$c exited $WAIT_RC"
done
ok=1
# the last safe-state entry is the kill's (an overloaded machine may show an earlier lapse of the
# lease, after which the plant obeyed the controller again: real time does not latch it)
line=$(grep -E "SAFE: ActuatorCommand lost" "$WORK/plant.log" | tail -n 1)
[ -n "$line" ] || die "the plant never went to the safe state"
echo "$line"
zero_ms=$(echo "$line" | sed -nE 's/.*zero force ([0-9.]+) ms after the last command.*/\1/p')
det_ms=$(echo "$line" | sed -nE 's/.*loss detected after ([0-9.]+) ms.*/\1/p')
echo "zero force $zero_ms ms after the last command (lease $LEASE ms); loss detected after $det_ms ms"
awk -v z="$zero_ms" -v l="$LEASE" 'BEGIN { exit !(z <= l) }' || { echo "FAIL: safe state later than one lease"; ok=0; }
grep -E "dock-latch-monitor: FAULT COMMAND_LOST raised: dock-impedance .*before contact" "$WORK/monitor.log" \
  || { echo "FAIL: the latch monitor reported no fault"; ok=0; }
grep -E "dock-gnc: ABORT at step [0-9]+: COMMAND_LOST before contact; guidance backs away" "$WORK/gnc.log" \
  || { echo "FAIL: GNC did not abort"; ok=0; }
# the recorded outcome: no contact, the Chaser moving away at the end, zero force after the safe step
v=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$WORK/out/summary.json")
c=$(sed -n 's/.*"contacts":[[:space:]]*\([0-9]*\).*/\1/p' "$WORK/out/summary.json")
echo "recorded verdict $v, $c contacts"
[ "$v" = NO_CAPTURE ] && [ "$c" = 0 ] || { echo "FAIL: expected NO_CAPTURE without contact"; ok=0; }
safe_step=$(echo "$line" | sed -nE 's/.*zero actuator force from step ([0-9]+).*/\1/p')
awk -F, -v s="$safe_step" 'NR > 1 && NR - 2 > s && $14 != 0 { bad++ } END { exit bad > 0 }' "$WORK/out/trajectory.csv" \
  || { echo "FAIL: nonzero F_c after the safe step $safe_step"; ok=0; }
v1=$(tail -n 1 "$WORK/out/trajectory.csv" | cut -d, -f3)
echo "Chaser base velocity at the end: $v1 m/s"
awk -v v="$v1" 'BEGIN { exit !(v < 0) }' || { echo "FAIL: the Chaser is not moving away"; ok=0; }
[ $ok -eq 1 ] || { dump_logs; exit 1; }
echo "ok: safe state ${zero_ms} ms after the last command (lease $LEASE ms), fault reported, approach aborted"
