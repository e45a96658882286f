#!/usr/bin/env python3
"""The judgement of units_stall.sh, from outside the plant: the unit runners' events
(tests/deploy/unit_runner.py), the recorder's recording.json and truth_rx.csv (the arrival time of
each PlantTruth sample at the recorder, CLOCK_MONOTONIC).
A stall within the ride-through (STALL_S <= 3 s): no unit killed by its watchdog, none restarted,
each exited 0 once; the run complete (every row, the final verdict); the recorder heard no
PlantTruth for at least STALL_S - 0.1 s in the middle of the run (the stall happened, and was
ridden through).
A stall beyond it: a clean, reported end, no restart loop. The plant, not killed by its watchdog,
exited 1 once (its unit does not restart it); the recording is not "complete"; every other unit's
node ended with a failure (exit 1: the plant left), was restarted once by its unit, got READY and
was still waiting for a new run when the runner's bound stopped it (no third start, no exit of
its own), at least 35 s after that restart: longer than the 30 s a node waits by default.
Prints the figures; exits 1 naming the first claim that fails.
Usage: check_units_stall.py WORK RUN_DIR STALL_S"""
import csv
import json
import os
import sys

from unit_events import events_of, fail  # beside this file

UNITS = ["plant", "gnc", "impedance", "monitor", "recorder"]
RIDE_THROUGH_S = 3.0  # [s] the peers' wait for a vanished plant (docs/fault-tolerance.md)
WAITED_AFTER_RESTART_S = 35.0  # [s] beyond the default --startup-timeout of 30 s


def check_units(work):
    for unit in UNITS:
        ev = events_of(work, unit)
        kinds = [e["event"] for e in ev]
        if "watchdog" in kinds:
            w = ev[kinds.index("watchdog")]
            fail("dock-%s was killed by its watchdog (silent %.2f s, WatchdogSec= of its unit)" % (unit, w["silent_s"]))
        exits = [e for e in ev if e["event"] == "exit"]
        if kinds.count("start") != 1 or len(exits) != 1:
            fail("dock-%s started %d times (exits: %s), expected once" % (unit, kinds.count("start"), exits))
        if exits[0]["status"] != 0:
            fail("dock-%s exited %s" % (unit, exits[0]["status"]))


def check_beyond(work, run_dir):
    ev = events_of(work, "plant")
    kinds = [e["event"] for e in ev]
    exits = [e for e in ev if e["event"] == "exit"]
    if "watchdog" in kinds:
        fail("the plant was killed by its watchdog, not ended by itself")
    if kinds.count("start") != 1 or len(exits) != 1 or exits[0]["status"] != 1:
        fail("the plant: %d starts, exits %s; expected one start and exit 1" % (kinds.count("start"), exits))
    t_plant_end = exits[0]["t"]
    waited = []
    for unit in UNITS[1:]:
        ev = events_of(work, unit)
        starts = [e for e in ev if e["event"] == "start"]
        exits = [e for e in ev if e["event"] == "exit"]
        kinds = [e["event"] for e in ev]
        if len(starts) != 2 or len(exits) != 2:
            fail("dock-%s: %d starts, %d exits (%s); expected its node to fail once and be restarted once"
                 % (unit, len(starts), len(exits), exits))
        if exits[0]["status"] != 1 or not exits[0]["failed"]:
            fail("dock-%s's first node exited %s, not 1 (the plant left)" % (unit, exits[0]["status"]))
        if "stop" not in kinds or kinds.index("stop") < kinds.index("start", kinds.index("start") + 1):
            fail("dock-%s's restarted node ended by itself (%s), it was not waiting for a new run" % (unit, exits[1]))
        if kinds.count("ready") != 2:
            fail("dock-%s's restarted node never got READY" % unit)
        stop_t = ev[kinds.index("stop")]["t"]
        if stop_t - starts[1]["t"] < WAITED_AFTER_RESTART_S:
            fail("dock-%s was watched only %.1f s after its restart" % (unit, stop_t - starts[1]["t"]))
        waited.append(stop_t - starts[1]["t"])
    if run_dir and os.path.isdir(run_dir):
        rec = json.load(open(os.path.join(run_dir, "recording.json")))
        if rec.get("run_end") == "complete":
            fail("the recording says complete after the plant was lost")
        end = rec.get("run_end")
    else:
        fail("no run folder (%r)" % run_dir)
    print("ok: a stall beyond the ride-through: the plant ended by itself (exit 1, no watchdog kill), the "
          "recording says %s; each peer failed once, was restarted once and waited %.0f-%.0f s for a new run"
          % (end, min(waited), max(waited)))
    return t_plant_end


def check_run(run_dir, stall_s):
    if not run_dir or not os.path.isdir(run_dir):
        fail("no run folder (%r)" % run_dir)
    rec = json.load(open(os.path.join(run_dir, "recording.json")))
    if rec.get("run_end") != "complete" or not rec.get("verdict_final"):
        fail("the run is not complete: run_end %s, verdict_final %s (%s)" % (rec.get("run_end"), rec.get("verdict_final"),
                                                                          rec.get("detail")))
    with open(os.path.join(run_dir, "truth_rx.csv")) as f:
        rx = [int(r["rx_ns"]) for r in csv.DictReader(f)]
    if len(rx) != rec["rows"]:
        fail("%d PlantTruth arrivals, %d rows" % (len(rx), rec["rows"]))
    gaps = [(b - a) * 1e-9 for a, b in zip(rx, rx[1:])]
    worst = max(gaps)
    at = gaps.index(worst)
    if worst < stall_s - 0.1:
        fail("the longest silence of the plant at the recorder is %.3f s, not the %.1f s stall" % (worst, stall_s))
    return rec["rows"], worst, at


def main(argv):
    work, run_dir, stall_s = argv[1], argv[2], float(argv[3])
    if stall_s > RIDE_THROUGH_S:
        check_beyond(work, run_dir)
        return
    check_units(work)
    rows, worst, at = check_run(run_dir, stall_s)
    verdict = json.load(open(os.path.join(run_dir, "summary.json")))["verdict"]
    print("ok: a %.1f s plant stall under the shipped units: no watchdog kill, no restart, every unit exit 0; "
          "the run complete (%d rows, verdict %s), the plant silent %.3f s at the recorder after step %d"
          % (stall_s, rows, verdict, worst, at))


if __name__ == "__main__":
    main(sys.argv)
