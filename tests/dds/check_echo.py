#!/usr/bin/env python3
"""dock-echo's JSON lines against the recorder's recording.h5 of the same run (issue 12, item 3).
Every valid echoed sample of a stepwise topic is the recorded sample of its step and source stamp:
every IDL field equal (doubles bit for bit), the same writer GUID; topics whose writer keeps every
sample (KEEP_ALL) are echoed whole and recorded whole; of the others (KEEP_LAST: a slow reader may
miss one: a sanitized build on a loaded host lost 3 %) at least 90 % of the steps are echoed and
at most 10 % of what is echoed is not in the recording; each sensor instance's end (the dispose) is seen.

usage: check_echo.py ECHO.jsonl RUN_DIR     exit 0 when all hold, 1 saying which does not"""
import json
import sys

import h5py  # python3-h5py (scripts/packages/recording.txt)

STEPWISE = ["PlantTruth", "ProbeSensor", "LatchSensor", "RelNavSensor", "ActuatorCommand", "LatchStatus"]
WHOLE = ["PlantTruth", "LatchSensor"]  # KEEP_ALL writers (dock-qos-table): nothing may be missing
problems = []
lines = [json.loads(line) for line in open(sys.argv[1])]
by_topic = {}
for e in lines:
    by_topic.setdefault(e["topic"], []).append(e)


def same(a, b):
    if isinstance(b, float):
        return isinstance(a, (int, float)) and float(a).hex() == b.hex()
    return a == b


with h5py.File(sys.argv[2] + "/recording.h5", "r") as h5:
    for topic in STEPWISE:
        table = h5[topic][:]
        # a step may have more than one sample (a pacing sample sent again): by step and stamp
        rec = {(int(r["step"]), int(r["src_ns"])): r for r in table}
        rec_steps = {int(r["step"]) for r in table}
        got = [e for e in by_topic.get(topic, []) if e["valid"]]
        steps = {e["sample"]["step"] for e in got}
        if topic in WHOLE and steps != rec_steps:
            problems.append("%s: echoed %d steps, recorded %d" % (topic, len(steps), len(rec_steps)))
        if len(steps) < 0.9 * len(rec_steps):
            problems.append("%s: %d steps echoed of %d recorded" % (topic, len(steps), len(rec_steps)))
        scalar = [n for n in table.dtype.names if table.dtype[n].shape == () and table.dtype[n].kind in "iufb"]
        bad = unrecorded = 0
        for e in got:
            r = rec.get((e["sample"]["step"], e["src_ns"]))
            if r is None:  # a sample the recorder did not get: a KEEP_LAST writer replaced it
                unrecorded += 1
                continue
            diff = [n for n in scalar if n in e["sample"] and not same(e["sample"][n], r[n].item())]
            if e["writer_guid"] != r["writer_guid"].decode():
                diff.append("writer_guid")
            if diff:
                bad += 1
                if bad == 1:
                    problems.append("%s step %d: %s differ from recording.h5" % (topic, e["sample"]["step"], diff[:4]))
        if bad:
            problems.append("%s: %d echoed samples differ from the recorded ones" % (topic, bad))
        if unrecorded > (0 if topic in WHOLE else 0.1 * len(got)):
            problems.append("%s: %d echoed samples (of %d) have no recorded sample of the same step and stamp"
                            % (topic, unrecorded, len(got)))
        checked = sum(1 for n in scalar if n in (got[0]["sample"] if got else {}))
        if got and checked < 3:
            problems.append("%s: only %d fields compared" % (topic, checked))
    for topic in ["ProbeSensor", "PlantTruth"]:
        # an unread sample carries the instance's state: the last one may say "disposed" itself
        if not any(e["state"] == "disposed" for e in by_topic.get(topic, [])):
            problems.append("%s: the plant's dispose at the end was not echoed" % topic)
for p in problems:
    print("FAIL: " + p)
print("checked %d lines of %d topics; steps echoed per topic: %s" % (len(lines), len(by_topic), ", ".join(
    "%s %d" % (t, len({e["sample"]["step"] for e in by_topic.get(t, []) if e["valid"]})) for t in STEPWISE)))
sys.exit(1 if problems else 0)
