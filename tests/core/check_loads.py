#!/usr/bin/env python3
"""summary.json's review quantities against the run's own rows and events, computed here
independently: peak contact force before the capture, peak capture-link force, peak |F_c|, the arm
stroke x2 - x1 and the drogue-link deflection x4 - x3 - l_t, and each contact's duration.
Usage: check_loads.py DOCK_SIM WORK [--set NAME=VALUE]..."""
import csv
import json
import shutil
import subprocess
import sys

sim, work, sets = sys.argv[1], sys.argv[2], sys.argv[3:]
shutil.rmtree(work, ignore_errors=True)  # dock-sim never overwrites a run: a fresh folder
subprocess.run([sim, "--out", work, *sets], check=True, stdout=subprocess.DEVNULL)
s = json.load(open(f"{work}/summary.json"))
rows = list(csv.DictReader(open(f"{work}/trajectory.csv")))
l_t = s["parameters"]["l_t"]
f = lambda r, k: float(r[k])
free = [f(r, "F_ix") for r in rows if r["mode"] == "FREE"]
held = [abs(f(r, "F_ix")) for r in rows if r["mode"] == "CAPTURED"]
stroke = [f(r, "x2") - f(r, "x1") for r in rows]
defl = [f(r, "x4") - f(r, "x3") - l_t for r in rows]
want = {"F_contact_peak": max(free + [0.0]), "F_link_peak": max(held + [0.0]),
        "F_c_peak": max(abs(f(r, "F_c")) for r in rows), "stroke_min": min(stroke), "stroke_max": max(stroke),
        "link_deflection_min": min(defl), "link_deflection_max": max(defl)}
bad = [f"{k}: summary {s['loads'][k]!r}, rows {v!r}" for k, v in want.items() if abs(s["loads"][k] - v) > 1e-12 * (1 + abs(v))]
ev = s["events"]
begins = [e["t"] for e in ev if e["kind"] == "CONTACT_BEGIN"]
ends = [e["t"] for e in ev if e["kind"] in ("CONTACT_END", "CAPTURE")]
durs = [e - b for b, e in zip(begins, ends)]
got = [d["duration"] for d in s["loads"]["contact_durations"]]
if len(durs) != len(got) or any(abs(a - b) > 1e-12 for a, b in zip(durs, got)) or not got:
    bad.append(f"contact durations: summary {got}, events {durs}")
for b in bad:
    print("FAIL:", b)
print("ok:", {k: round(v, 6) for k, v in want.items()}, "contacts", [round(d, 6) for d in durs]) if not bad else None
sys.exit(1 if bad else 0)
