#!/usr/bin/env python3
"""dock-explore prob-map (issue 15, item 5):
1. each row of the map (one k_f) is prob-u with that k_f set (--set k_f=K): the same counts in every
   cell, on the same draws;
2. U dispersed by +-0.05 m/s: in each cell P is known from the threshold at that k_f (dock-design
   --refine --set k_f=K): (U + 0.05 - U*) / 0.1 clipped to [0, 1] lies within Wilson's 99.9 % interval;
3. nothing dispersed: each cell's P is the threshold's step at its k_f, and the JSON says so.
Usage: check_prob_map.py BIN WORK"""
import csv
import json
import math
import shutil
import subprocess
import sys
from study_checks import bad, run, wilson  # noqa: E402

bindir, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
EXPLORE, DESIGN = f"{bindir}/dock-explore", f"{bindir}/dock-design"


W, GRID, KF = 0.05, "0.6:0.72:4", "k_f=200:1400:3"
MC = ["--disperse", f"U={W}", "--runs", "200", "--seed", "3"]
run(EXPLORE, "prob-map", "--out", f"{work}/map", "--quiet", "--U", GRID, "--y", KF, *MC)
cells = list(csv.DictReader(open(f"{work}/map/prob-map.csv")))
for kf in sorted({c["k_f"] for c in cells}, key=float):
    row = [c for c in cells if c["k_f"] == kf]
    out = f"{work}/u_{float(kf):g}"
    run(EXPLORE, "prob-u", "--out", out, "--quiet", "--set", f"k_f={kf}", "--U", GRID, *MC)
    pu = list(csv.DictReader(open(f"{out}/prob-u.csv")))
    u_first = json.loads(run(DESIGN, "--refine", "--json", "--set", f"k_f={kf}").stdout)["refined"]["U_first_latch"]
    for c, p in zip(row, pu):
        if (c["U"], c["first_impact_latches"]) != (p["U"], p["first_impact_latches"]):
            bad.append(f"k_f = {kf}, U = {c['U']}: the map counts {c['first_impact_latches']}, prob-u {p['first_impact_latches']}")
        U, k, n = float(c["U"]), int(c["first_impact_latches"]), int(c["runs"])
        known = min(1.0, max(0.0, (U + W - u_first) / (2 * W)))
        lo, hi = wilson(k, n, 3.2905267314919255)
        if not lo <= known <= hi:
            bad.append(f"k_f = {kf}, U = {U}: P = {k / n:.3f}, 99.9 % [{lo:.3f}, {hi:.3f}], not the known {known:.3f}")
    print(f"1-2. k_f = {float(kf):g}: U* = {u_first:.6f}, P = {[c['P'] for c in row]} = prob-u's")

# 3. nothing dispersed
run(EXPLORE, "prob-map", "--out", f"{work}/none", "--quiet", "--U", GRID, "--y", KF, "--runs", "2")
js = json.load(open(f"{work}/none/prob-map.json"))
if js["dispersed"] is not False:
    bad.append("nothing dispersed: the JSON does not say dispersed false")
for c in csv.DictReader(open(f"{work}/none/prob-map.csv")):
    u_first = json.loads(run(DESIGN, "--refine", "--json", "--set", f"k_f={c['k_f']}").stdout)["refined"]["U_first_latch"]
    if float(c["P"]) != (1.0 if float(c["U"]) >= u_first else 0.0) or c["ci95_lo"] != "":
        bad.append(f"nothing dispersed, k_f = {c['k_f']}, U = {c['U']}: P = {c['P']} (interval '{c['ci95_lo']}'), U* = {u_first}")
print("3. nothing dispersed: every cell is its threshold's step, without an interval")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
