#!/bin/sh
# The deployment as documented (issue 10): the five components started exactly as their
# installed systemd units start them (ExecStart, EnvironmentFile, the installed role configs),
# one per namespace host, then the controller killed (SIGKILL) in a guided approach before
# contact. The documented response, judged from outside the processes (the kill instant and the
# recorder's rows and arrival times, tests/deploy/kill_timing.py): zero force 2-12 ms after the
# last command, the FaultReport at the recorder within 95-200 ms (one 100 ms lease: every unit
# runs in real time), GNC backs away (from the recorded rows: tests/deploy/check_backs_away.py).
# The units run secured (each role its folder of the host's keystore, made here with the installed
# dock-keystore), so this is the secured stack as shipped.
# Usage: as_units.sh SRC BUILD_DIR WORK DOMAIN
set -u
SRC=$1 BUILD=$2 WORK=$3 DOMAIN=$4
. "$SRC/tests/deploy/installed_hosts.sh"
units_up
start_unit dock-gnc gnc 10.77.0.11 gnc
start_unit dock-impedance chaser 10.77.0.12 impedance
start_unit dock-latch-monitor target 10.77.0.13 monitor
start_unit dock-recorder sim 10.77.0.14 recorder
start_unit dock-plant sim 10.77.0.14 plant
i=0
while ! grep -q "dock-plant: RUNNING" "$WORK/plant.log" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
grep -q "dock-plant: RUNNING" "$WORK/plant.log" || fail "the plant never ran"
sleep 0.8
# the kill and its instant on CLOCK_MONOTONIC (the recorder's clock) in one process
imp=$(pgrep -f -n "dock-impedance --domain $DOMAIN") || fail "no dock-impedance process"
kill_ns=$(python3 -c 'import os, sys, time; os.kill(int(sys.argv[1]), 9); print(time.monotonic_ns())' "$imp") ||
  fail "could not kill dock-impedance"
for l in plant gnc monitor recorder; do
  eval "p=\$PID_$l"
  j=0
  while kill -0 "$p" 2>/dev/null && [ $j -lt 300 ]; do sleep 0.1; j=$((j + 1)); done
  kill -0 "$p" 2>/dev/null && fail "dock-$l did not end by itself"
  wait "$p"; rc=$?
  [ $rc -eq 0 ] || fail "dock-$l exited $rc"
done
windows="2 12 95 200"
[ -n "${DOCK_SANITIZED:-}" ] && windows="2 40 90 600" # several times slower: the normal build's figure is the claim
# shellcheck disable=SC2086
# the unit's --runs: the run's own folder, the only one in it
run_dir=$(ls -d "$WORK"/state/runs/*-dock1 2>/dev/null)
[ "$(echo "$run_dir" | grep -c .)" -eq 1 ] || fail "not one run folder in $WORK/state/runs: '$run_dir'"
timing=$(python3 "$SRC/tests/deploy/kill_timing.py" "$run_dir" "$kill_ns" $windows 2>&1); trc=$?
[ $trc -eq 77 ] && { echo "$timing"; dock_skip "the controller had stopped before the kill"; } # a sanitized build whose controller stalled
[ $trc -eq 0 ] || fail "$timing"
# GNC backs away, from the recorded rows (its ThrustCommand samples, the Chaser's closing velocity)
away=$(/usr/bin/python3 "$SRC/tests/deploy/check_backs_away.py" "$run_dir" 2>&1) || fail "GNC did not back away: $away"
echo "ok: the stack as its installed units start it (all in real time): $timing; GNC backed away: $away"
