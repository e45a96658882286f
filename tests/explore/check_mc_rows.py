#!/usr/bin/env python3
"""A Monte Carlo row is the dock-sim run of its draw: with only the Target's k_t dispersed (the
controller's design is then the truth's), each row's verdict, peak loads, strokes and first
contact's duration equal those of dock-sim run at the drawn k_t, to the bit.
Usage: check_mc_rows.py BIN WORK"""
import csv
import json
import shutil
import subprocess
import sys

bindir, work = sys.argv[1:3]
subprocess.run([f"{bindir}/dock-explore", "montecarlo", "--set", "U=0.663", "--runs", "6", "--seed", "3",
                "--disperse", "k_t=10%", "--out", f"{work}/mc", "--quiet"], check=True, stdout=subprocess.DEVNULL,
               stderr=subprocess.DEVNULL)
keys = ["F_contact_peak", "F_link_peak", "F_c_peak", "stroke_min", "stroke_max", "link_deflection_min",
        "link_deflection_max"]
bad = 0
for row in csv.DictReader(open(f"{work}/mc/montecarlo.csv")):
    out = f"{work}/run{row['run']}"
    shutil.rmtree(out, ignore_errors=True)  # dock-sim never overwrites a run: a fresh folder each time
    subprocess.run([f"{bindir}/dock-sim", "--set", "U=0.663", "--set", f"k_t={row['k_t']}", "--out", out], check=True,
                   stdout=subprocess.DEVNULL)
    s = json.load(open(f"{out}/summary.json"))
    want = {k: s["loads"][k] for k in keys}
    want["contact1_duration"] = s["t_first_contact_end"] - s["t_first_contact"]
    want["verdict"] = s["verdict"]
    for k, v in want.items():
        got = row[k] if k == "verdict" else float(row[k] or "nan")
        if got != v:
            bad += 1
            print(f"FAIL: run {row['run']} (k_t = {row['k_t']}): {k} = {got!r} in the study, {v!r} by dock-sim")
print(f"{'ok' if not bad else 'FAIL'}: 6 Monte Carlo rows against dock-sim, {bad} differences")
sys.exit(1 if bad else 0)
