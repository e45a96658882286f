#!/bin/sh
# Boot order under the shipped units: the SIM host (dock-plant, dock-recorder) is up EARLY_S
# seconds before the GNC, Chaser and Target hosts, longer than the 30 s a node waits for its
# peers by default. Every unit run as systemd runs it (tests/deploy/unit_runner.py), secured, real
# time, case F guided, T = 8 s. Judged from outside the nodes (the runners' events, the recording):
#   - the plant's and the recorder's units were started (READY) within 10 s of their start, long
#     before any peer existed: a target's start does not wait for the other hosts;
#   - neither was restarted or ended while waiting: each started once and exited 0 at the end of
#     the run, which is complete.
# Usage: units_boot_order.sh SRC BUILD_DIR WORK DOMAIN EARLY_S
set -u
SRC=$1 BUILD=$2 WORK=$3 DOMAIN=$4 EARLY_S=$5
. "$SRC/tests/deploy/installed_hosts.sh"
RUN_FOR=$((EARLY_S + 60)) # [s] each runner's bound
units_up
start_units_run sim
sleep "$EARLY_S"
start_units_run rest
wait_runners
verdict=$(python3 - "$WORK" "$run_dir" "$EARLY_S" <<'PY'
import json, os, sys
work, run_dir, early = sys.argv[1], sys.argv[2], float(sys.argv[3])
def fail(why):
    print(why)
    sys.exit(1)
for unit in ["plant", "recorder", "gnc", "impedance", "monitor"]:
    ev = [json.loads(l) for l in open(os.path.join(work, unit + ".events"))]
    kinds = [e["event"] for e in ev]
    exits = [e for e in ev if e["event"] == "exit"]
    if kinds.count("start") != 1 or len(exits) != 1 or exits[0]["status"] != 0 or "stop" in kinds:
        fail("dock-%s: %d starts, exits %s; expected one start and exit 0 at the end of the run" % (unit, kinds.count("start"), exits))
    if unit in ("plant", "recorder"):
        ready = [e["t"] for e in ev if e["event"] == "ready"]
        if not ready or ready[0] - ev[0]["t"] > 10:
            fail("dock-%s's unit was not started (READY) within 10 s, before its peers' hosts were up" % unit)
if not run_dir or not os.path.isdir(run_dir):
    fail("not one run folder (%r)" % run_dir)
rec = json.load(open(os.path.join(run_dir, "recording.json")))
if rec.get("run_end") != "complete":
    fail("the recording is not complete: %s" % rec.get("run_end"))
print("ok: the SIM host up %.0f s before the others: the plant and the recorder READY at once, waited, "
      "started once, the run complete (%d rows)" % (early, rec["rows"]))
PY
) || fail "$verdict"
echo "$verdict"
