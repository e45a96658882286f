#!/usr/bin/env python3
"""recording.h5 of a lockstep dock-launch run (issue 12): a table per topic of the QoS table, the
counts of the steps, PlantTruth equal to trajectory.csv double for double, the attributes. Judged
against the bus, not the recorder's own accounting: every stepwise topic the stack sends each
period (the sensors, the command, the status) has exactly the steps 0..last, whatever
recording.json says, and received equals rows; every IDL member's unit (sequence elements too)
is the IDL's, read from idl/*.idl here, not from the recorder's map.

usage: check_recording_h5.py BIN_DIR RUN_DIR     exit 0 when all hold, 1 saying which does not
"""
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "idl"))
import idl_fields  # noqa: E402 (the project's IDL reader: the same rules the build uses)

import h5py  # python3-h5py (scripts/packages/recording.txt): missing is a failure, not a skip

bin_dir, run = sys.argv[1], sys.argv[2]
problems = []


def check(ok, what):
    if not ok:
        problems.append(what)


qos = subprocess.run([bin_dir + "/dock-qos-table"], capture_output=True, text=True, check=True).stdout
topics = [line.split("`")[1] for line in qos.splitlines() if line.startswith("| `")]
check(len(topics) == 11, "dock-qos-table lists %d topics, not 11" % len(topics))
with open(run + "/trajectory.csv") as f:
    rows = list(csv.DictReader(f))
summary = json.load(open(run + "/summary.json"))
rec = json.load(open(run + "/recording.json"))
periods = len(rows)  # every row k has its sensor samples and its command (the last one too)
check(summary["samples"] == len(rows), "summary.json samples %s, trajectory.csv %d rows" % (summary["samples"], len(rows)))

def idl_units():
    """{struct: [(member, unit, element struct or None)]} from idl/*.idl, as idl_fields.py reads them."""
    d = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "idl")
    out = {}
    for f in sorted(os.listdir(d)):
        if f.endswith(".idl") and not f.startswith("bad"):
            structs, _ = idl_fields.parse(open(os.path.join(d, f)).read())
            for name, fields in structs:
                # a leading _ escapes an IDL keyword ("_component"): the C member and the column lose it
                out[name] = [(m["name"].lstrip("_"), m["unit"] or idl_fields.RULE_UNITS.get(m["name"]), m["elem"])
                             for m in fields]
    return out


def text(x):
    return x.decode() if isinstance(x, bytes) else x


def check_units(h5, topics):
    idl = idl_units()
    for name in topics:
        if name not in h5 or name not in idl:
            check(name in idl, "the IDL has no struct %s" % name)
            continue
        ds = h5[name]
        units = dict(zip([text(x) for x in ds.attrs["field_names"]], [text(x) for x in ds.attrs["field_units"]]))
        for member, unit, elem in idl[name]:
            want = unit if unit is not None else "-"
            if elem is None:
                check(units.get(member) == want, "%s.%s: unit %r, the IDL's %r" % (name, member, units.get(member), want))
                continue
            for e, eu, _ in idl.get(elem, []):  # a sequence: each element member has its own unit
                w = eu if eu is not None else "-"
                got = units.get(member + "." + e)
                check(got == w, "%s.%s.%s: unit %r, the IDL's %r" % (name, member, e, got, w))


with h5py.File(run + "/recording.h5", "r") as h5:
    for name in topics:
        check(name in h5, "recording.h5 has no table %s" % name)
    n = {name: h5[name].shape[0] for name in topics if name in h5}
    for name in ("ProbeSensor", "ActuatorCommand", "LatchSensor", "RelNavSensor", "LatchStatus"):
        check(n.get(name) == periods, "%s: %s rows, %d periods" % (name, n.get(name), periods))
        steps = list(h5[name]["step"]) if name in h5 else []
        check(steps == list(range(periods)), "%s: its steps are not 0..%d in order" % (name, periods - 1))
    check(n.get("PlantTruth") == len(rows), "PlantTruth: %s rows, trajectory.csv %d" % (n.get("PlantTruth"), len(rows)))
    check(n.get("ScenarioParams") == 1 and n.get("ApproachPlan") == 1, "ScenarioParams/ApproachPlan: not one row each")
    for name, entry in rec["recording_h5"]["topics"].items():
        check(entry["rows"] == n.get(name), "recording.json says %s rows of %s, the file %s" % (entry["rows"], name, n.get(name)))
        check(entry.get("missing", 0) == 0, "recording.json: %s has %s missing in lockstep" % (name, entry.get("missing")))
        if "received" in entry:
            check(entry["received"] == n.get(name), "recording.json says %s received of %s, the file has %s rows"
                  % (entry["received"], name, n.get(name)))
    check(rec["recording_h5"]["topics"]["ProbeSensor"]["loss_possible"], "ProbeSensor's KEEP_LAST 1 writer not said lossy")
    check(not rec["recording_h5"]["topics"]["PlantTruth"]["loss_possible"], "PlantTruth's KEEP_ALL writer said lossy")

    truth = h5["PlantTruth"][:]
    cols = ["x1", "v1", "x2", "v2", "x3", "v3", "x4", "v4", "y3", "vy3"]
    for k, (r, h) in enumerate(zip(rows, truth)):
        want = [float(r["t"])] + [float(r[c]) for c in cols] + [float(r[c]) for c in ("F_ix", "F_iy", "F_c", "F_thr", "F_c_applied")]
        got = [h["t"]] + list(h["x"]) + [h["F_ix"], h["F_iy"], h["F_c"], h["F_thr"], h["F_c_applied"]]
        same = all(a == b for a, b in zip(want, got)) and int(r["cmd_step"]) == h["cmd_step"] and h["step"] == k
        same = same and (r["mode"] == "CAPTURED") == (h["mode"] == 1)
        if not same:
            problems.append("PlantTruth row %d differs from trajectory.csv: %s against %s" % (k, got, want))
            break
    check(all(truth["src_ns"] > 0) and all(truth["refused"] == 0), "PlantTruth: a source timestamp missing or a row refused")
    check(len(set(truth["writer_guid"])) == 1 and len(truth["writer_guid"][0]) == 32, "PlantTruth: not one writer GUID")

    ds = h5["PlantTruth"]
    units = dict(zip([s.decode() if isinstance(s, bytes) else s for s in ds.attrs["field_names"]],
                     [s.decode() if isinstance(s, bytes) else s for s in ds.attrs["field_units"]]))
    check(units.get("F_ix") == "N" and units.get("t") == "s" and units.get("src_ns") == "ns", "PlantTruth units: %s" % units)
    check(set(units) >= set(truth.dtype.names), "PlantTruth: a column without a unit")
    check_units(h5, topics)
    attrs = h5.attrs
    check(attrs["scenario_hash"].decode() == open(run + "/recording.run").read().split()[1], "scenario_hash differs from recording.run")
    check(b"m1" in attrs["scenario_ini"], "no scenario text")
    check(b"| `PlantTruth` |" in attrs["qos_table"], "no QoS table in the attributes")
    check(len(attrs["version"]) > 0 and len(attrs["git_revision"]) > 0, "no version")
    check("KEEP_ALL" in str(ds.attrs["qos"][0]), "PlantTruth: its qos attribute does not say KEEP_ALL")

for p in problems:
    print("FAIL:", p)
if not problems:
    print("recording.h5: %d tables; ProbeSensor, ActuatorCommand, LatchSensor %d rows = the periods; PlantTruth %d rows "
          "equal to trajectory.csv" % (len(topics), periods, len(rows)))
sys.exit(1 if problems else 0)
