#!/bin/sh
# Kill the impedance controller (SIGKILL) in a guided approach, in real time, where contact would
# otherwise happen (guided, T = 8 s: contact at 4.2 s without the kill) and, with MODE after,
# once contact has begun. Judged from outside the plant (the kill instant on this host's clock,
# the recorder's rows and arrival times: tests/deploy/kill_timing.py):
#  - zero actuator force 2-12 ms after the last command (the 5-period, 6 ms age bound counts from
#    the command's sample: a last command that arrived late reaches it sooner), and every
#    row after it at zero force;
#  - FaultReport COMMAND_LOST at the recorder LEASE-5 to LEASE+100 ms after the last command (one
#    lease, given to every node as --lease-ms LEASE, plus the monitor's and the recorder's delivery);
#  - before contact: GNC aborts and backs away, from the recorded rows (tests/deploy/check_backs_away.py:
#    its ThrustCommand samples point away from the Target, the Chaser's closing velocity falls);
#    the verdict is reported (the unpowered probe still drifts into the drogue: a rebound or even
#    a capture);
#    after contact: GNC does not abort;
#  - every other process ends by itself, the recorder writes its files.
# Usage: kill_controller.sh SRC BIN WORK DOMAIN LEASE_MS [before|after]
set -u
# In a network namespace of its own (only lo, gone with its last process): no other run on
# this machine can see or disturb this one, whatever its DDS domain.
if [ -z "${DOCK_OWN_NETNS:-}" ]; then
  export DOCK_OWN_NETNS=1
  exec unshare -n sh "$0" "$@"
fi
ip link set lo up || { echo "FAIL: cannot bring up lo in the test's namespace"; exit 1; }
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 LEASE=$5 MODE=${6:-before}
. "$SRC/tests/deploy/lib.sh"
. "$SRC/tests/skip.sh"
trap stop_all EXIT
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
COMMON="--time realtime --startup-timeout 20 --step-timeout 5 --lease-ms $LEASE"
GNC_FLAGS="--set approach=guided --set T=8"
PLANT_FLAGS=""
start_stack_loopback
wait_log plant "dock-plant: RUNNING" 20 || die "the plant never started"
if [ "$MODE" = after ]; then
  if ! wait_log monitor "dock-latch-monitor: impact 1 begins" 20; then
    # nothing was killed yet: an abort means a lease lapse of the loaded machine stopped the approach
    if grep -q "dock-gnc: ABORT" "$WORK/gnc.log"; then
      dock_skip "a lease lapse of the loaded machine aborted the approach before contact (nothing shown; the start-up lease lapse is an open bug of the latch monitor)"
    fi
    die "contact never began"
  fi
else
  sleep 0.8
  # a lease lapse of a loaded machine before the kill already stopped the approach: the kill
  # would show nothing of its own (the plant at zero force, GNC backing away before it)
  if grep -q "dock-gnc: ABORT" "$WORK/gnc.log"; then
    dock_skip "a lease lapse of the loaded machine aborted the approach before the kill (nothing shown; the start-up lease lapse is an open bug of the latch monitor)"
  fi
fi
# the kill and its instant on CLOCK_MONOTONIC (the recorder's clock) in one process
kill_ns=$(python3 -c 'import os, sys, time; os.kill(int(sys.argv[1]), 9); print(time.monotonic_ns())' "$PID_impedance") ||
  die "could not kill dock-impedance"
echo "killed dock-impedance (pid $PID_impedance) $([ "$MODE" = after ] && echo "after contact began" || echo "0.8 s into the run")"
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
# the fault at the recorder: one lease (the deployment's --lease-ms) after the last command, plus
# at most 100 ms for the monitor's and the recorder's delivery
windows="2 12 $((LEASE - 5)) $((LEASE + 100))"
[ -n "${DOCK_SANITIZED:-}" ] && windows="2 40 $((LEASE - 10)) $((LEASE + 500))" # several times slower: the normal build's figure is the claim
# shellcheck disable=SC2086
timing=$(python3 "$SRC/tests/deploy/kill_timing.py" "$WORK/out" "$kill_ns" $windows 2>&1); trc=$?
[ $trc -eq 77 ] && { echo "$timing"; dock_skip "the controller had stopped before the kill"; } # a sanitized build whose controller stalled
[ $trc -eq 0 ] || { echo "$timing"; ok=0; }
echo "from the recorded rows: $timing"
if [ "$MODE" = after ]; then
  grep -E "dock-latch-monitor: FAULT COMMAND_LOST raised: dock-impedance .*contact had begun" "$WORK/monitor.log" \
    || { echo "FAIL: the latch monitor reported no fault after contact"; ok=0; }
  grep -E "dock-gnc: fault COMMAND_LOST at step [0-9]+ after contact began: no abort" "$WORK/gnc.log" \
    || { echo "FAIL: GNC did not hold"; ok=0; }
  grep -q "dock-gnc: ABORT" "$WORK/gnc.log" && { echo "FAIL: GNC aborted after contact had begun"; ok=0; }
else
  grep -E "dock-latch-monitor: FAULT COMMAND_LOST raised: dock-impedance .*before contact" "$WORK/monitor.log" \
    || { echo "FAIL: the latch monitor reported no fault"; ok=0; }
  # GNC backs away, judged from the recorded rows (its ThrustCommand samples on the bus and the
  # Chaser's closing velocity), not from its own log line
  /usr/bin/python3 "$SRC/tests/deploy/check_backs_away.py" "$WORK/out" || { echo "FAIL: GNC did not back away"; ok=0; }
  # The recorded outcome is reported, not asserted: the base backs away, but the probe, unpowered
  # on its joint, keeps its velocity and still reaches the drogue, where it rebounds or is even
  # captured, depending on the kill instant (both seen; docs/decisions.md). Without the kill:
  # contact at 4.2 s, latched.
  v=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$WORK/out/summary.json")
  c=$(sed -n 's/.*"contacts":[[:space:]]*\([0-9]*\).*/\1/p' "$WORK/out/summary.json")
  [ -n "$v" ] || { echo "FAIL: no verdict recorded"; ok=0; }
  v1=$(tail -n 1 "$WORK/out/trajectory.csv" | cut -d, -f3)
  echo "recorded verdict $v, $c contacts; Chaser base velocity at the end $v1 m/s"
fi
[ $ok -eq 1 ] || { dump_logs; exit 1; }
echo "ok ($MODE contact): $timing; the plant's own report: zero force ${zero_ms} ms, loss detected after ${det_ms} ms"
