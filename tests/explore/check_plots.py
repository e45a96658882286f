#!/usr/bin/env python3
"""The studies' figures (issue 15, item 5), read from the gnuplot scripts dock-explore runs: a fake
gnuplot first on PATH keeps each script and draws a stand-in figure. Checked:
- no enhanced text: the terminal is noenhanced, so k_ty and e_star print as written;
- every axis label ends with its unit in brackets;
- montecarlo's axes are the user's (--plot-x, --plot-y), on the CSV columns of those names, and a
  name that is no column is refused (exit 2, one line);
- fig4 plots the lowest first-impact latch velocity against k_f (fig4_curves.csv), with eq. 28's
  line, and shows the paper's point only on case F's mission (STUDY.json says why not otherwise).
Usage: check_plots.py DOCK_EXPLORE WORK"""
import csv
import json
import os
import re
import shutil
import stat
import subprocess
import sys

explore, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
fakebin, capture = f"{work}/bin", f"{work}/scripts"
os.makedirs(fakebin)
os.makedirs(capture)
FAKE = f"""#!{sys.executable}
import re, shutil, sys
text = open(sys.argv[1]).read()
outs = re.findall(r"set output '([^']+)'", text)
for o in outs:
    open(o, "w").write("png")
shutil.copy(sys.argv[1], "{capture}/" + (outs[0].split(".")[0] if outs else "none") + ".gp")
"""
open(f"{fakebin}/gnuplot", "w").write(FAKE)
os.chmod(f"{fakebin}/gnuplot", stat.S_IRWXU)
env = dict(os.environ, PATH=f"{fakebin}:{os.environ['PATH']}")
bad = []


def study(name, *args, status=0):
    out = f"{work}/{name}"
    r = subprocess.run([explore, *args, "--out", out, "--quiet"], env=env, capture_output=True, text=True, timeout=300)
    if r.returncode != status:
        bad.append(f"{name}: exit {r.returncode}, expected {status}: {r.stderr.strip()[:300]}")
    return out, r


def script(fig, name):
    path = f"{capture}/{fig}.gp"
    text = open(path).read() if os.path.exists(path) else ""
    os.rename(path, f"{capture}/{name}.gp") if text else bad.append(f"{name}: no gnuplot script for {fig}.png")
    return text


def labels_and_terminal(name, text):
    for term in re.findall(r"term = (.*)", text):
        if re.search(r"(?<!no)enhanced", term):
            bad.append(f"{name}: the terminal keeps enhanced text: {term}")
    if "noenhanced" not in text:
        bad.append(f"{name}: no noenhanced terminal")
    for axis, label in re.findall(r"set ([xy])label '([^']*)'", text):
        if not re.search(r"\[[^\]]+\]$", label):
            bad.append(f"{name}: the {axis} axis '{label}' has no unit")


for name, args in (("fig6", ["fig6"]), ("map", ["map", "--x", "k_ty=80:120:3", "--y", "e_star=0.8:1:3", "--set", "U=0.7"]),
                   ("map_U", ["map", "--x", "U=0.6:0.7:3", "--y", "k_f=300:500:2"])):
    study(name, *args)
    labels_and_terminal(name, script(args[0], name))

# montecarlo: the user's axes
out, _ = study("mc", "montecarlo", "--set", "U=0.663", "--runs", "20", "--disperse", "k_t=10%", "--disperse", "k_ty=10%",
               "--plot-x", "k_ty", "--plot-y", "F_c_peak")
text = script("montecarlo", "mc")
labels_and_terminal("mc", text)
head = next(csv.reader(open(f"{out}/montecarlo.csv"))) if os.path.exists(f"{out}/montecarlo.csv") else []
use = re.search(r"'montecarlo.csv' skip 1 using (\d+):(\d+):", text)
if "set xlabel 'k_ty [N/m]'" not in text or "set ylabel 'F_c_peak [N]'" not in text:
    bad.append("mc: the axes are not k_ty [N/m] and F_c_peak [N]")
if not use or max(int(use[1]), int(use[2])) > len(head) or (head[int(use[1]) - 1], head[int(use[2]) - 1]) != ("k_ty", "F_c_peak"):
    bad.append(f"mc: the figure plots columns {use.groups() if use else None} of {head}")
study("mc_default", "montecarlo", "--set", "U=0.663", "--runs", "5", "--disperse", "m3=5%")
t = script("montecarlo", "mc_default")
labels_and_terminal("mc_default", t)
if "set xlabel 'm3 [kg]'" not in t or "set ylabel 'run [-]'" not in t:
    bad.append("mc_default: the default axes are not the dispersed m3 and the run index")
_, r = study("mc_bad", "montecarlo", "--runs", "5", "--plot-y", "nonsense", status=2)
if len(r.stderr.strip().splitlines()) != 1 or "--plot-y 'nonsense'" not in r.stderr:
    bad.append(f"mc_bad: {r.stderr.strip()!r}")

# fig4: U against k_f with eq. 28, the paper's point on case F only
small = ["fig4", "--kt", "300:500:2", "--m2", "40:40:1", "--m3", "20:20:1", "--kf-ratio", "0.5:1.5:3", "--golden", "1"]
out, _ = study("fig4", *small)
text = script("fig4", "fig4")
labels_and_terminal("fig4", text)
if not re.search(r"'fig4_curves.csv' skip 1 using \(.*?\? \$5 : NaN\):6", text):
    bad.append("fig4: no curve of fig4_curves.csv's U_first_latch (column 6) against k_f (column 5)")
if "set xlabel 'k_f [N/m]'" not in text or "eq. 28" not in text:
    bad.append("fig4: no panel against k_f [N/m] with eq. 28's line")
if "paper" not in text or json.load(open(f"{out}/fig4.json")).get("paper_point") is None:  # noqa
    bad.append("fig4: case F's figure lacks the paper's point")
out, _ = study("fig4_other", *small, "--set", "m1=900")
text = script("fig4", "fig4_other")
j = json.load(open(f"{out}/fig4.json"))
if "paper" in text or j.get("paper_point") is not None or "m1" not in j.get("paper_point_note", ""):
    bad.append(f"fig4 with m1 = 900: the paper's point is shown ({j.get('paper_point')}, {j.get('paper_point_note')})")

for b in bad:
    print("FAIL:", b)
if not bad:
    print(f"ok: {len(os.listdir(capture))} scripts: noenhanced, units on every axis, the user's Monte Carlo axes,"
          " fig4 against k_f with eq. 28, the paper's point on case F only")
sys.exit(1 if bad else 0)
