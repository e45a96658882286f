#!/bin/sh
# A long cut of the controller's link under the shipped units: every unit run as systemd runs it
# (tests/deploy/unit_runner.py: the installed unit files' Restart=, RestartSec=, start limits),
# one per namespace host, secured, real time, case F guided, T = 24 s. One second into the run the
# Chaser host's link goes down (ip link set av0 down, as a pulled cable or an admin) for CUT_S s.
# Judged from outside the controller (tests/deploy/check_units_cut.py): the runners' events, the
# cut's instants (CLOCK_MONOTONIC, taken here) and the recorder's rows and arrival times:
#   - dock-impedance's unit never hits its start limit, and its last node gets READY, runs to the
#     end of the run and exits 0 (a controller that failed for good after the cut fails this);
#   - the plant applies that controller's fresh commands again: after the link is up, rows whose
#     command is the step before theirs (cmd_step = k - 1), at least a second of them;
#   - every other unit exits 0 once, and the recording is complete.
# Usage: units_cut.sh SRC BUILD_DIR WORK DOMAIN CUT_S
set -u
SRC=$1 BUILD=$2 WORK=$3 DOMAIN=$4 CUT_S=$5
SCENARIO_T=24
. "$SRC/tests/deploy/installed_hosts.sh"
RUN_FOR=60 # [s] each runner's bound: the run takes 24 s after a start-up of a few
units_up
start_units_run all
wait_plant_running
sleep 1
# the cut and its instants in one process (CLOCK_MONOTONIC, the recorder's clock): down when
# `ip link set down` has returned, up when `ip link set up` was called
cut=$(python3 -c 'import subprocess, sys, time
ns, t = sys.argv[1], float(sys.argv[2])
subprocess.run(["ip", "-n", ns, "link", "set", "av0", "down"], check=True)
down = time.monotonic_ns()
time.sleep(t)
up = time.monotonic_ns()
subprocess.run(["ip", "-n", ns, "link", "set", "av0", "up"], check=True)
print(down, up)' "$PREFIX-chaser" "$CUT_S") || fail "cannot cut and restore the chaser link"
down_ns=${cut% *} up_ns=${cut#* }
echo "the chaser link was down for $(( (up_ns - down_ns) / 1000000 )) ms"
wait_runners
verdict=$(python3 "$SRC/tests/deploy/check_units_cut.py" "$WORK" "$run_dir" "$down_ns" "$up_ns" 2>&1) || fail "$verdict"
echo "$verdict"
