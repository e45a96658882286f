#!/usr/bin/env python3
"""dock-explore prob-u against a probability known from the threshold (issue 15, item 5), as
check_study_correctness.py does for montecarlo:
1. U dispersed by +-0.05 m/s (uniform, absolute) around each U of the grid: a run latches at impact 1
   exactly when its drawn U is at or above case F's threshold U* (dock-design --refine's bracket), so
   P(U) = (U + 0.05 - U*) / 0.1, clipped to [0, 1]. At each U:
   - run by run (prob-u-runs.csv), the verdict is montecarlo's at that U with the same seed and
     dispersion (the same draws), and the count is the number of montecarlo's drawn velocities at or
     above U* (when none falls inside the bracket);
   - the study's interval is Wilson's 95 % (computed here), and the known P lies inside Wilson's
     99.9 % interval (a 95 % one misses the truth in 1 point of 20);
   - with the same draws at every U the count never falls as U rises.
2. Nothing dispersed: P is 1 at every U at or above U* and 0 below, no interval (null), and the report
   says "nothing dispersed".
Usage: check_prob_u.py BIN WORK"""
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


j = json.loads(run(DESIGN, "--refine", "--json").stdout)["refined"]
u_first, u_below = j["U_first_latch"], j["U_below"]
W, RUNS, SEED = 0.05, 400, "3"
grid = "0.6:0.72:7"

# 1. the known probability
out = f"{work}/disp"
run(EXPLORE, "prob-u", "--out", out, "--quiet", "--U", grid, "--disperse", f"U={W}", "--runs", str(RUNS), "--seed", SEED)
points = json.load(open(f"{out}/prob-u.json"))["points"]
runs = list(csv.DictReader(open(f"{out}/prob-u-runs.csv")))
last = -1
for pt in points:
    U, k, n = pt["U"], pt["first_impact_latches"], pt["runs"]
    mc = f"{work}/mc_{U:.3f}"
    run(EXPLORE, "montecarlo", "--out", mc, "--quiet", "--set", f"U={U!r}", "--disperse", f"U={W}", "--runs", str(RUNS),
        "--seed", SEED)
    rows = list(csv.DictReader(open(f"{mc}/montecarlo.csv")))
    k_mc = sum(r["verdict"] == "LATCHED_FIRST_IMPACT" for r in rows)
    k_thr = sum(float(r["U"]) >= u_first for r in rows)
    inside = sum(u_below < float(r["U"]) < u_first for r in rows)
    if k != k_mc:
        bad.append(f"U = {U}: prob-u counts {k} first-impact latches, montecarlo on the same draws {k_mc}")
    mine = [x["first_impact_at_each_U"][points.index(pt)] == "1" for x in runs]
    differ = [i for i, r in enumerate(rows) if mine[i] != (r["verdict"] == "LATCHED_FIRST_IMPACT")]
    if differ:
        bad.append(f"U = {U}: {len(differ)} runs differ from montecarlo's rows of the same draws, e.g. run {differ[0]}")
    if inside == 0 and k != k_thr:
        bad.append(f"U = {U}: {k} latches, but {k_thr} drawn velocities are at or above U* = {u_first}")
    p_known = min(1.0, max(0.0, (U + W - u_first) / (2 * W)))
    w95, w999 = wilson(k, n, 1.959963984540054), wilson(k, n, 3.2905267314919255)
    ci = pt["ci95_wilson"]
    if ci is None or any(abs(a - b) > 1e-12 for a, b in zip(ci, w95)):
        bad.append(f"U = {U}: the interval {ci} is not Wilson's 95 % {w95}")
    if not w999[0] <= p_known <= w999[1]:
        bad.append(f"U = {U}: P = {pt['p']:.4f}, 99.9 % {w999}, does not hold the known {p_known:.4f}")
    if k < last:
        bad.append(f"U = {U}: {k} latches, fewer than {last} at the U before on the same draws")
    last = k
    print(f"1. U = {U:.3f}: P = {pt['p']:.4f} [{ci[0]:.4f}, {ci[1]:.4f}], known {p_known:.4f}; montecarlo {k_mc}, "
          f"threshold {k_thr} of {n}")

# 2. nothing dispersed
out = f"{work}/none"
r = run(EXPLORE, "prob-u", "--out", out, "--U", grid, "--runs", "3")
js = json.load(open(f"{out}/prob-u.json"))
if js["dispersed"] is not False or "nothing dispersed" not in r.stdout:
    bad.append(f"nothing dispersed is not said: dispersed = {js['dispersed']}, report {r.stdout[:200]!r}")
for pt in js["points"]:
    want = 1.0 if pt["U"] >= u_first else 0.0
    if pt["p"] != want or pt["ci95_wilson"] is not None:
        bad.append(f"nothing dispersed, U = {pt['U']}: P = {pt['p']}, interval {pt['ci95_wilson']}; expected {want}, null")
print(f"2. nothing dispersed: P = {[pt['p'] for pt in js['points']]} against U* = {u_first:.6f}")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
