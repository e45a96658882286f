#!/usr/bin/env python3
"""From the recorded rows, not GNC's log: after a fault before contact, GNC backs away.

"GNC aborts and backs away" was asserted from GNC's own log line; a GNC that logs ABORT but
never tells guidance passed, its Chaser still closing at +0.56 m/s at the end. Here the claim is
judged from what the recorder heard on the bus and what the plant recorded:
  - the abort's instant: the first active COMMAND_LOST FaultReport before contact
    (recording.json, the recorder's log of the FaultReport samples), step a;
  - the thrust GNC commands (recording.h5 ThrustCommand, the bus samples) over the WINDOW_S
    after a + RESPONSE steps: every one points away from the Target (F_thr < 0) and on average
    at least half the scenario's thrust_max (back-away saturates the velocity loop);
  - the Chaser's closing velocity u = v1 - v4 (base minus Target base, trajectory.csv) falls over
    that window by at least half of thrust_max * WINDOW_S / m1 (the full back-away thrust on the
    Chaser base, whose probe is unpowered), and at the end of the run it is not closing.
Prints the figures; exits 1 saying which claim fails (an empty or missing file is a failure).
Usage: check_backs_away.py RUN_DIR
"""
import configparser
import csv
import json
import os
import sys

import h5py  # python3-h5py (scripts/packages/recording.txt): missing is a failure, not a skip

RESPONSE = 20  # [steps] GNC's reaction: the next RelNavSensor sample (1 step seen) and slack
WINDOW_S = 0.5  # [s] the back-away window judged
END_CLOSING_MAX = 0.01  # [m/s] "not closing" at the end: station keeping may leave a crawl


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def main():
    run = sys.argv[1]
    faults = json.load(open(run + "/recording.json"))["faults"]
    lost = [f for f in faults if f["kind"] == "COMMAND_LOST" and f["active"] and not f["contact_begun"]]
    if not lost:
        fail("no active COMMAND_LOST FaultReport before contact recorded: nothing to back away from")
    a = int(lost[0]["step"])
    with h5py.File(run + "/recording.h5", "r") as h5:
        ini = h5["ScenarioParams"][0]["ini"].decode()
        thr = h5["ThrustCommand"][:]
    prm = configparser.ConfigParser(inline_comment_prefixes=(";",))
    prm.read_string(ini)
    m1, thrust_max = prm.getfloat("chaser", "m1"), prm.getfloat("approach", "thrust_max")
    rows = list(csv.DictReader(open(run + "/trajectory.csv")))
    dt = float(rows[1]["t"]) - float(rows[0]["t"]) if len(rows) > 1 else 0.0
    if dt <= 0.0:
        fail("trajectory.csv has fewer than two rows")
    w = round(WINDOW_S / dt)
    lo, hi = a + RESPONSE, a + RESPONSE + w
    if hi >= len(rows):
        fail("the run ends %d steps after the fault at step %d: no %g s window to judge" % (len(rows) - a, a, WINDOW_S))
    cmds = [float(c["F_thr"]) for c in thr if lo < int(c["step"]) <= hi]
    if len(cmds) < w // 4:
        fail("%d ThrustCommand samples recorded in steps %d-%d (of %d periods)" % (len(cmds), lo + 1, hi, w))
    toward = [f for f in cmds if not f < 0.0]
    mean = sum(cmds) / len(cmds)
    u = [float(r["v1"]) - float(r["v4"]) for r in rows]
    du = u[hi] - u[lo]
    need = 0.5 * thrust_max * WINDOW_S / m1
    applied = sum(float(r["F_thr"]) for r in rows[lo:hi]) / w  # [N] mean thrust the plant applied
    if os.environ.get("DOCK_SANITIZED"):
        # a sanitized GNC under load writes a third of its periods (190 of 500 seen), and the plant
        # applies a fresh thrust only: the velocity is judged against what was applied, of which a
        # tenth of thrust_max at least; the normal build's figure above is the claim
        if applied > -0.1 * thrust_max:
            fail("the plant applied %.1f N on average after the abort, not a tenth of thrust_max away" % applied)
        need = 0.5 * -applied * WINDOW_S / m1
    print("fault at step %d; ThrustCommand in steps %d-%d: %d samples, mean %.1f N (thrust_max %g N), %d not away; "
          "applied %.1f N; closing velocity %.4f -> %.4f m/s (%+.4f, need <= %.4f), at the end %.4f m/s"
          % (a, lo + 1, hi, len(cmds), mean, thrust_max, len(toward), applied, u[lo], u[hi], du, -need, u[-1]))
    if toward:
        fail("%d ThrustCommand samples after the abort do not point away from the Target (first %g N)" % (len(toward), toward[0]))
    if mean > -0.5 * thrust_max:
        fail("the back-away thrust averages %.1f N, not at least half of thrust_max %g N" % (mean, thrust_max))
    if du > -need:
        fail("the Chaser's closing velocity changed by %+.4f m/s over %g s after the abort, not by <= %.4f" % (du, WINDOW_S, -need))
    if u[-1] > END_CLOSING_MAX:
        fail("the Chaser is still closing at %+.4f m/s at the end of the run" % u[-1])


main()
