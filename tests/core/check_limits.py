#!/usr/bin/env python3
"""The user's limits (U_max, stroke_max, F_c_max) in dock-sim's summary.json and text, judged here
from the run's own rows: the arm travel abs(x2 - x1 - L0) and the peak abs(F_c) computed from
trajectory.csv, U from the summary. Each case sets the limits on either side of the run's value,
so that OK and FAILS both occur, and leaves one out ("no limit").
Usage: check_limits.py DOCK_SIM WORK"""
import csv
import json
import shutil
import subprocess
import sys

sim, work = sys.argv[1], sys.argv[2]
bad = []


def run(name, *sets):
    out = f"{work}/{name}"
    shutil.rmtree(out, ignore_errors=True)
    text = subprocess.run([sim, "--out", out, *sets], check=True, capture_output=True, text=True).stdout
    s = json.load(open(f"{out}/summary.json"))
    rows = list(csv.DictReader(open(f"{out}/trajectory.csv")))
    return s, rows, text


# the run's own values, from a run without limits
s, rows, _ = run("free", "--set", "U=0.7")
L0 = s["parameters"]["L0"]
travel = max(abs(float(r["x2"]) - float(r["x1"]) - L0) for r in rows)
fc = max(abs(float(r["F_c"])) for r in rows)
U = s["U"]
if s["limits"]["U_max"]["verdict"] != "no limit" or s["limits"]["stroke_max"]["verdict"] != "no limit":
    bad.append(f"limits not given are judged: {s['limits']}")
if s["limits"]["U_max"]["limit"] is not None:
    bad.append("a limit not given is not null in summary.json")
print(f"run at U = {U}: travel {travel:.6f} m, peak |F_c| {fc:.3f} N")

cases = [  # (U_max, stroke_max, F_c_max): each verdict expected
    ((U * 1.01, travel * 1.01, fc * 1.01), ("OK", "OK", "OK")),
    ((U * 0.99, travel * 0.99, fc * 0.99), ("FAILS", "FAILS", "FAILS")),
]
for i, (lim, want) in enumerate(cases):
    sets = []
    for name, v in zip(("U_max", "stroke_max", "F_c_max"), lim):
        sets += ["--set", f"{name}={v!r}"]
    s, rows, text = run(f"case{i}", "--set", "U=0.7", *sets)
    for name, v, w in zip(("U_max", "stroke_max", "F_c_max"), lim, want):
        got = s["limits"][name]
        if got["verdict"] != w or got["limit"] != v:
            bad.append(f"{name} = {v}: summary says {got}, expected {w}")
        line = next((ln for ln in text.splitlines() if ln.startswith(f"limit {name} ")), "")
        if f" {w}: " not in line:
            bad.append(f"{name} = {v}: dock-sim prints {line!r}, expected {w}")
    if s["limits_ok"] != (want == ("OK", "OK", "OK")):
        bad.append(f"case {i}: limits_ok = {s['limits_ok']}")
    # the saturated run's own peak equals F_c_max: the law was clamped there
    if want[2] == "FAILS":
        peak = max(abs(float(r["F_c"])) for r in rows)
        if abs(peak - lim[2]) > 1e-9 * lim[2]:
            bad.append(f"saturated at F_c_max = {lim[2]}: peak |F_c| {peak}")
for b in bad:
    print("FAIL:", b)
if not bad:
    print("ok: OK and FAILS judged as the rows say, for U_max, stroke_max and F_c_max")
sys.exit(1 if bad else 0)
