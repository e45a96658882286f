#!/bin/sh
# Kill the latch monitor (SIGKILL) in the middle of a lockstep run and start a new one: it
# rejoins, replays the durable LatchSensor history and resumes; nothing else is restarted, and
# the run's files are byte-identical to dock-sim's.
# Usage: restart_monitor.sh SRC BIN WORK DOMAIN [SCENARIO_FLAG]...
set -u
# In a network namespace of its own (only lo, gone with its last process): no other run on
# this machine can see or disturb this one, whatever its DDS domain.
if [ -z "${DOCK_OWN_NETNS:-}" ]; then
  export DOCK_OWN_NETNS=1
  exec unshare -n sh "$0" "$@"
fi
ip link set lo up || { echo "FAIL: cannot bring up lo in the test's namespace"; exit 1; }
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4
shift 4
. "$SRC/tests/deploy/lib.sh"
trap stop_all EXIT
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
"$BIN/dock-sim" "$@" --out "$WORK/sim" >"$WORK/sim.txt" 2>&1 || die "dock-sim failed"
COMMON="--startup-timeout 20 --step-timeout 15"
GNC_FLAGS="$*"
PLANT_FLAGS=""
start_stack_loopback
wait_log monitor "impact 1 begins" 30 || die "the run never reached impact 1"
kill -KILL "$PID_monitor"
echo "killed dock-latch-monitor (pid $PID_monitor) after impact 1"
wait_log plant "LatchStatus lost at step [0-9]+" 5 || die "the plant did not notice the lost monitor"
grep -E "LatchStatus lost" "$WORK/plant.log"
sleep 0.5
kill -0 "$PID_plant" 2>/dev/null || die "the plant did not wait for the monitor"
start_monitor monitor2
echo "started a new dock-latch-monitor (pid $PID_monitor2)"
for c in plant monitor2 gnc impedance recorder; do
  wait_exit "$(pid_of $c)" 30 || die "$c did not end"
  [ "$WAIT_RC" -eq 0 ] || die "$c exited $WAIT_RC"
done
grep -E "LatchStatus from dock-latch-monitor alive again" "$WORK/plant.log" || die "the plant never saw the monitor back"
grep -E "dock-latch-monitor: verdict" "$WORK/monitor2.log" || die "the new monitor gave no verdict"
v_sim=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$WORK/sim.txt")
v_rec=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$WORK/out/summary.json")
echo "dock-sim: $v_sim, the restarted stack: $v_rec"
# the new monitor's LatchStatus history (from step 0) is a newly matched writer's, no flood for
# the plant (which would raise FaultReport INPUT_FLOOD) or GNC
grep -h "flood on LatchStatus" "$WORK/plant.log" "$WORK/gnc.log" && die "the restarted monitor's history was taken for a flood"
cmp "$WORK/sim/trajectory.csv" "$WORK/out/trajectory.csv" || die "trajectory.csv differs from dock-sim's"
cmp "$WORK/sim/summary.json" "$WORK/out/summary.json" || die "summary.json differs from dock-sim's"
echo "ok: the monitor resumed after a restart; trajectory.csv and summary.json byte-identical to dock-sim"
