#!/bin/sh
# A stalled plant under the shipped units: every unit run as systemd runs it (its own Type=notify,
# WatchdogSec=, Restart=, RestartSec= and start limits, by tests/deploy/unit_runner.py, from the
# installed unit files), one per namespace host, secured, in real time (case F, guided, T = 8 s).
# The plant is stopped (SIGSTOP) STALL_S seconds mid-approach, then continued. Judged from outside
# the plant: the runner's events (starts, READY, watchdog kills, exit statuses), the recorder's
# files (recording.json, the arrival times in truth_rx.csv) and the others' exit statuses.
#   STALL_S within the ride-through (docs/fault-tolerance.md: a vanished writer is waited for 3 s):
#     no unit is killed or restarted, every one exits 0 once, the run is complete (8001 rows, the
#     final verdict) and the recorder heard nothing from the plant for at least STALL_S - 0.1 s.
#   STALL_S beyond it: a clean, reported end, no restart loop (tests/deploy/check_units_stall.py):
#     the plant ends by itself (exit 1, not the watchdog), the recording is not complete, every
#     other node fails once, is restarted once and then waits for a new run until the runners'
#     bound, more than 35 s later (the default start-up wait is 30 s).
# Usage: units_stall.sh SRC BUILD_DIR WORK DOMAIN STALL_S
set -u
SRC=$1 BUILD=$2 WORK=$3 DOMAIN=$4 STALL_S=$5
. "$SRC/tests/deploy/installed_hosts.sh"
RUN_FOR=60 # [s] each runner's bound: the run takes 8 s after a start-up of a few; beyond the
# ride-through, the restarted nodes are watched until then
units_up
start_units_run all
wait_plant_running
sleep 1
plant=$(python3 -c 'import json, sys; print([json.loads(l) for l in open(sys.argv[1])][0]["pid"])' "$WORK/plant.events") ||
  fail "no start of the plant in its runner's events"
python3 -c 'import os, sys, time; p = int(sys.argv[1]); os.kill(p, 19); time.sleep(float(sys.argv[2])); os.kill(p, 18)' \
  "$plant" "$STALL_S" || fail "could not stop and continue the plant (pid $plant)"
echo "the plant (pid $plant) was stopped for $STALL_S s"
wait_runners
verdict=$(python3 "$SRC/tests/deploy/check_units_stall.py" "$WORK" "$run_dir" "$STALL_S" 2>&1) || fail "$verdict"
echo "$verdict"
