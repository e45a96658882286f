#!/usr/bin/env python3
"""Every Monte Carlo run can be run again (issue 15, item 3), with m2 dispersed so that the
controller's design (nominal) is not the plant's truth:
- `--rerun I` gives the study row of run I again, bit for bit (verdict, contacts, pawl peak,
  post-impact velocity, latch time, penetration, loads, strokes, first contact's duration);
- the dock-sim command it prints writes the same trajectory.csv and summary.json, byte for byte;
- its scenario.ini holds the drawn values exactly and design.ini the held design (m_f, k_f, b_f);
- `--keep-runs worst` keeps the ten worst runs of the JSON, each with its row's verdict;
- montecarlo.json's numbers read back to the CSV's doubles (the worst cases' drawn values), and
  it names the version, the git revision and the command line.
Usage: check_rerun.py BIN WORK"""
import csv
import json
import os
import shlex
import shutil
import subprocess
import sys

bindir, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
study = ["montecarlo", "--set", "U=0.663", "--runs", "40", "--seed", "4", "--disperse", "m2=5%", "--disperse",
         "k_t=10%", "--out", f"{work}/mc"]
subprocess.run([f"{bindir}/dock-explore", *study, "--quiet", "--keep-runs", "worst"], check=True,
               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
rows = {int(r["run"]): r for r in csv.DictReader(open(f"{work}/mc/montecarlo.csv"))}
js = json.load(open(f"{work}/mc/montecarlo.json"))
bad = []
num = lambda v: float("nan") if v in ("", None) else float(v)
same = lambda a, b: a == b or (a != a and b != b)
# the JSON's numbers against the CSV's, and its provenance
for w in js["worst_cases"]:
    for k in ("m2", "k_t"):
        if w[k] != float(rows[w["run"]][k]):
            bad.append(f"montecarlo.json worst case run {w['run']}: {k} = {w[k]!r}, the CSV {rows[w['run']][k]}")
if not (js.get("software", {}).get("git_revision") and js.get("command_line", [None])[1:2] == ["montecarlo"]):
    bad.append("montecarlo.json names no version, revision or command line")
# --keep-runs worst: the ten worst, each with its row's verdict
kept = js.get("kept_runs", [])
if kept != [w["run"] for w in js["worst_cases"]]:
    bad.append(f"kept runs {kept}, the worst cases {[w['run'] for w in js['worst_cases']]}")
for i in kept:
    s = json.load(open(f"{work}/mc/runs/run_{i}/summary.json"))
    if s["verdict"] != rows[i]["verdict"]:
        bad.append(f"kept run {i}: {s['verdict']}, its row {rows[i]['verdict']}")
# --rerun I against its row, then the printed dock-sim command against --rerun
for i in (7, kept[0]):
    out = subprocess.run([f"{bindir}/dock-explore", *study, "--rerun", str(i)], check=True, capture_output=True,
                         text=True).stdout
    d = f"{work}/mc/run_{i}"
    s = json.load(open(f"{d}/summary.json"))
    r = rows[i]
    want = {"verdict": s["verdict"], "contacts": float(s["contacts"]),
            "y3_peak_after_first_impact": num(s["y3_peak_after_first_impact"]),
            "U_rel_post_first": num(s["U_rel_post_first"]), "t_latch": num(s["t_latch"]),
            "max_penetration": s["max_penetration"],
            "contact1_duration": s["t_first_contact_end"] - s["t_first_contact"]}
    want.update({k: s["loads"][k] for k in ("F_contact_peak", "F_link_peak", "F_c_peak", "stroke_min", "stroke_max",
                                           "link_deflection_min", "link_deflection_max")})
    for k, v in want.items():
        got = r[k] if k == "verdict" else num(r[k])
        if not same(got, v):
            bad.append(f"--rerun {i}: {k} = {v!r}, the study row {got!r}")
    ini = open(f"{d}/scenario.ini").read()
    if f"m2 = {float(r['m2'])!r}" not in ini and f"m2 = {r['m2']}" not in ini:
        bad.append(f"--rerun {i}: scenario.ini does not hold the drawn m2 = {r['m2']}")
    design = open(f"{d}/design.ini").read()
    if not all(f"{k} = " in design for k in ("m_f", "k_f", "b_f")) or "m2 = 40\n" not in design:
        bad.append(f"--rerun {i}: design.ini does not hold the nominal design")
    cmd = next(l.split(": ", 1)[1] for l in out.splitlines() if l.startswith("again outside the study: "))
    argv = shlex.split(cmd)
    shutil.rmtree(f"{d}/dock-sim", ignore_errors=True)  # dock-sim never overwrites a run's folder
    subprocess.run([f"{bindir}/{argv[0]}", *argv[1:]], check=True, stdout=subprocess.DEVNULL)
    for f in ("trajectory.csv", "summary.json"):
        if open(f"{d}/{f}", "rb").read() != open(f"{d}/dock-sim/{f}", "rb").read():
            bad.append(f"run {i}: the printed dock-sim command wrote another {f}")
for b in bad:
    print("FAIL:", b)
print(f"ok: runs 7 and {kept[0]} re-run bit for bit, inside and outside the study; {len(kept)} worst kept"
      if not bad else "")
sys.exit(1 if bad else 0)
