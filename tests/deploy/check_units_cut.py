#!/usr/bin/env python3
"""The judgement of units_cut.sh, from outside the controller: the unit runners' events
(tests/deploy/unit_runner.py), the cut's instants (CLOCK_MONOTONIC) and the recorder's files
(trajectory.csv: each row's cmd_step, the step of the command the plant applied; truth_rx.csv:
the arrival of each row's PlantTruth at the recorder, CLOCK_MONOTONIC).
  - dock-impedance's unit never hit its start limit; its last node got READY and exited 0 by
    itself, at the end of the run;
  - after the link was up, the plant applied fresh commands again (cmd_step within the 5-period
    bound of its row's step), the first within BACK_WITHIN_S, for at least FRESH_MIN_S of the run;
  - every other unit started once and exited 0; the recording is complete.
Prints the figures; exits 1 naming the first claim that fails.
Usage: check_units_cut.py WORK RUN_DIR DOWN_NS UP_NS"""
import csv
import json
import os
import sys

from unit_events import events_of, fail  # beside this file

BOUND = 5  # [periods] the plant's command age bound (--max-command-age, default)
FRESH_MIN_S = 1.0  # [s] of rows with fresh commands after the link came back
BACK_WITHIN_S = 5.0  # [s] the first of them after the link came back: a participant try a second, the start
DT_S = 0.001  # [s] the control period of case F


def check_controller(work):
    ev = events_of(work, "impedance")
    kinds = [e["event"] for e in ev]
    if "restart_limit" in kinds:
        fail("dock-impedance's unit hit its start limit after %d starts: the controller is failed for good"
             % kinds.count("start"))
    exits = [e for e in ev if e["event"] == "exit"]
    last_start = len(kinds) - 1 - kinds[::-1].index("start")
    if "ready" not in kinds[last_start:]:
        fail("dock-impedance's last node never got READY")
    if "stop" in kinds[last_start:] or not exits or exits[-1]["status"] != 0:
        fail("dock-impedance's last node did not end the run by itself with 0 (exits %s)" % exits)
    return kinds.count("start"), [e["status"] for e in exits]


def check_others(work):
    for unit in ["plant", "gnc", "monitor", "recorder"]:
        ev = events_of(work, unit)
        exits = [e for e in ev if e["event"] == "exit"]
        if [e["event"] for e in ev].count("start") != 1 or len(exits) != 1 or exits[0]["status"] != 0:
            fail("dock-%s: expected one start and exit 0, got exits %s" % (unit, exits))


def fresh_after(run_dir, up_ns):
    with open(os.path.join(run_dir, "truth_rx.csv")) as f:
        rx = {int(r["step"]): int(r["rx_ns"]) for r in csv.DictReader(f)}
    fresh = 0
    first = None
    with open(os.path.join(run_dir, "trajectory.csv")) as f:
        for k, row in enumerate(csv.DictReader(f)):
            if rx.get(k, 0) <= up_ns:
                continue
            cmd = int(row["cmd_step"])
            if cmd >= 0 and 0 < k - cmd <= BOUND + 1:
                fresh += 1
                if first is None:
                    first = rx[k]
    return fresh, first


def main(argv):
    work, run_dir, down_ns, up_ns = argv[1], argv[2], int(argv[3]), int(argv[4])
    starts, statuses = check_controller(work)
    check_others(work)
    if not run_dir or not os.path.isdir(run_dir):
        fail("not one run folder (%r)" % run_dir)
    rec = json.load(open(os.path.join(run_dir, "recording.json")))
    if rec.get("run_end") != "complete":
        fail("the recording is not complete: %s (%s)" % (rec.get("run_end"), rec.get("detail")))
    fresh, first = fresh_after(run_dir, up_ns)
    if fresh * DT_S < FRESH_MIN_S:
        fail("after the link came back the plant applied fresh commands in %d rows only (%.3f s), not %.1f s"
             % (fresh, fresh * DT_S, FRESH_MIN_S))
    if (first - up_ns) * 1e-9 > BACK_WITHIN_S:
        fail("the first fresh command came %.2f s after the link, not within %.0f s" % ((first - up_ns) * 1e-9, BACK_WITHIN_S))
    print("ok: a %.1f s cut of the controller's link under the shipped units: dock-impedance started %d times "
          "(exits %s), no start limit; fresh commands applied again %.3f s after the link came back, in %d rows; "
          "every other unit exit 0, the recording complete"
          % ((up_ns - down_ns) * 1e-9, starts, statuses, (first - up_ns) * 1e-9, fresh))


if __name__ == "__main__":
    main(sys.argv)
