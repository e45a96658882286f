#!/usr/bin/env python3
"""dock-explore robust-kf against dock-design run alone (issue 15, item 5):
1. each row (one k_f) is dock-design --robust P --set k_f=K with the same dispersions, runs and seed:
   the same bracket and the same P at both ends (2 ulp on velocities: cJSON's 15 digits), and its
   single-run threshold is dock-design --refine --set k_f=K's;
2. with nothing dispersed every run is the nominal one, so the robust velocity is the single-run
   threshold itself;
3. bad input (--P 0, --P 1.5, --kf with a value not positive) is refused in one line.
Usage: check_robust_kf.py BIN WORK"""
import csv
import json
import math
import shutil
import subprocess
import sys
from study_checks import bad, run  # noqa: E402

bindir, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
EXPLORE, DESIGN = f"{bindir}/dock-explore", f"{bindir}/dock-design"


def near(a, b):
    return (a is None and b is None) or (a is not None and b is not None and abs(a - b) <= 2 * math.ulp(b))


MC = ["--runs", "40", "--seed", "7", "--disperse", "k_t=10%", "--disperse", "m3=5%"]
run(EXPLORE, "robust-kf", "--out", f"{work}/disp", "--quiet", "--kf", "200:1400:3", "--P", "0.8", *MC)
rows = list(csv.DictReader(open(f"{work}/disp/robust-kf.csv")))
for r in rows:
    kf = r["k_f"]
    d = json.loads(run(DESIGN, "--robust", "0.8", "--set", f"k_f={kf}", *MC, "--json", "--threads", "2").stdout)["refined"]
    f = json.loads(run(DESIGN, "--refine", "--set", f"k_f={kf}", "--json").stdout)["refined"]
    got = [float(r[k]) for k in ("U_robust", "U_robust_below", "P_at_U_robust", "P_at_U_below", "U_first_latch")]
    want = [d["U_first_latch"], d["U_below"], d["P_at_U_first"], d["P_at_U_below"], f["U_first_latch"]]
    if not all(near(g, w) for g, w in zip(got, want)):
        bad.append(f"k_f = {kf}: the study has {got}, dock-design --robust/--refine {want}")
    print(f"1. k_f = {float(kf):g}: U_robust = {got[0]:.6f} (P {got[2]}), dock-design --robust {want[0]:.6f} (P {want[2]});"
          f" threshold {got[4]:.6f}")

run(EXPLORE, "robust-kf", "--out", f"{work}/none", "--quiet", "--kf", "200:1400:3", "--runs", "3")
for r in csv.DictReader(open(f"{work}/none/robust-kf.csv")):
    if r["U_robust"] != r["U_first_latch"] or r["U_robust_below"] != r["U_below"]:
        bad.append(f"nothing dispersed, k_f = {r['k_f']}: robust {r['U_robust']} is not the threshold {r['U_first_latch']}")
print("2. nothing dispersed: the robust velocity is the single-run threshold at every k_f")

for args, text in ((["--P", "0"], "--P '0': expected a probability in (0, 1]"), (["--P", "1.5"], "--P '1.5'"),
                   (["--kf", "0:100:3"], "--kf: values must be positive")):
    r = run(EXPLORE, "robust-kf", "--out", f"{work}/bad", *args, status=2)
    lines = r.stderr.strip().splitlines()
    if len(lines) != 1 or text not in lines[0]:
        bad.append(f"robust-kf {' '.join(args)}: expected one line with {text!r}, got {r.stderr.strip()!r}")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
