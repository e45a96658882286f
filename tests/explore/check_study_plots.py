#!/usr/bin/env python3
"""The figures of the studies added for issue 15 item 5 (sensitivity, delay, prob-u, compare,
prob-map, robust-kf), read from the gnuplot scripts dock-explore runs, as check_plots.py does for the
others: a fake gnuplot first on PATH keeps each script. Checked:
- no enhanced text (the terminal is noenhanced: k_f and e_star print as written);
- every axis label (x, y, colour box) ends with its unit in brackets;
- each plotted column is the CSV column the figure means (its header names it), so a new column
  cannot shift a curve onto the wrong quantity unseen;
- every STUDY.json parses without NaN or Infinity (a number that is not finite is null), has no
  "nan"/"inf" strings, and carries its provenance: version, git revision, command line.
Usage: check_study_plots.py DOCK_EXPLORE SCENARIOS WORK"""
import csv
import json
import os
import re
import shutil
import stat
import subprocess
import sys

explore, scen, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
fakebin, capture = f"{work}/bin", f"{work}/scripts"
os.makedirs(fakebin)
os.makedirs(capture)
open(f"{fakebin}/gnuplot", "w").write(f"""#!{sys.executable}
import re, shutil, sys
text = open(sys.argv[1]).read()
outs = re.findall(r"set output '([^']+)'", text)
for o in outs:
    open(o, "w").write("png")
shutil.copy(sys.argv[1], "{capture}/" + (outs[0][:-len(".png.tmp")] if outs else "none") + ".gp")
""")
os.chmod(f"{fakebin}/gnuplot", stat.S_IRWXU)
env = dict(os.environ, PATH=f"{fakebin}:{os.environ['PATH']}")
bad = []

# study, its arguments, and per CSV the (1-based column, header name, text that plots it) it must draw
F = f"{scen}/case_F.ini"
STUDIES = [
    ("sensitivity", ["--vary", "K_i", "--vary", "e_star", "--tol", "1e-3"], {"sensitivity.csv": [(7, "change", "):7 with boxes")]}),
    ("delay", ["--dt", "0.001", "--max-delay", "1", "--tol", "1e-3"],
     {"delay.csv": [(3, "delay_s", "1000 * $3"), (4, "U_first_latch", "):4 with"), (17, "E_added", "):17 with")]}),
    ("prob-u", ["--U", "0.6:0.7:3", "--runs", "4", "--disperse", "k_t=5%"], {"prob-u.csv": [(1, "U", "using 1:4:5:6"),
                                                                                       (4, "P", "using 1:4:5:6"),
                                                                                       (5, "ci95_lo", "using 1:4:5:6"),
                                                                                       (6, "ci95_hi", "using 1:4:5:6")]}),
    ("compare", ["--case", F, "--case", F], {"compare.csv": [(4, "U_min_eq28", "):4 with"), (5, "U_min_anchored", "):5 with"),
                                                              (7, "U_first_latch", "):7 with"), (9, "U_flown", "):9 with"),
                                                              (13, "F_contact_peak", "):13 with"), (15, "F_c_peak", "):15 with")]}),
    ("prob-map", ["--U", "0.6:0.7:2", "--y", "k_f=300:500:2", "--runs", "2"],
     {"prob-map.csv": [(3, "U", "using 3:4:7"), (4, "k_f", "using 3:4:7"), (7, "P", "using 3:4:7")]}),
    ("robust-kf", ["--kf", "300:500:2", "--runs", "2", "--tol", "1e-3"],
     {"robust-kf.csv": [(2, "U_robust", "using 1:2"), (7, "U_first_latch", "using 1:7")]}),
]

def no_constant(c):
    raise ValueError(f"JSON constant {c}")


def strings(j):
    if isinstance(j, dict):
        return [x for v in j.values() for x in strings(v)]
    if isinstance(j, list):
        return [x for v in j for x in strings(v)]
    return [j] if isinstance(j, str) else []


def check_json(name, path, argv):
    try:
        j = json.load(open(path), parse_constant=no_constant)
    except (OSError, ValueError) as e:
        bad.append(f"{name}: {path}: {e}")
        return
    if [x for x in strings(j) if x.lower() in ("nan", "inf", "-inf", "infinity")]:
        bad.append(f"{name}: a number written as a string in {path}")
    sw = j.get("software", {})
    if not sw.get("version") or not sw.get("git_revision") or j.get("command_line") != argv or j.get("study") != name:
        bad.append(f"{name}: {path} lacks its provenance: software {sw}, command line {j.get('command_line')}")


for name, args, columns in STUDIES:
    out = f"{work}/{name}"
    r = subprocess.run([explore, name, *args, "--out", out, "--quiet"], env=env, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        bad.append(f"{name}: exit {r.returncode}: {r.stderr.strip()[:300]}")
        continue
    path = f"{capture}/{name}.gp"
    text = open(path).read() if os.path.exists(path) else ""
    if not text:
        bad.append(f"{name}: no gnuplot script for {name}.png")
        continue
    if "noenhanced" not in text or re.search(r"(?<!no)enhanced", " ".join(re.findall(r"term = (.*)", text))):
        bad.append(f"{name}: the terminal keeps enhanced text")
    labels = re.findall(r"set (x|y|cb)label '([^']*)'", text)
    if not labels:
        bad.append(f"{name}: no axis labels")
    for axis, label in labels:
        if not re.search(r"\[[^\]]+\]$", label):
            bad.append(f"{name}: the {axis} axis '{label}' has no unit")
    for file, cols in columns.items():
        head = next(csv.reader(open(f"{out}/{file}")))
        for col, want, plotted in cols:
            if col > len(head) or head[col - 1] != want:
                bad.append(f"{name}: column {col} of {file} is {head[col - 1] if col <= len(head) else 'missing'}, not {want}")
            if plotted not in text:
                bad.append(f"{name}: the script does not plot {want} as '{plotted}'")
    check_json(name, f"{out}/{name}.json", [explore, name, *args, "--out", out, "--quiet"])
    print(f"{name}: {len(labels)} labels with units, columns {[c[1] for cs in columns.values() for c in cs]}")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
