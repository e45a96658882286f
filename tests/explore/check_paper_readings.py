#!/usr/bin/env python3
"""docs/paper-figures.md against fresh runs: its table is what tools/paper_readings.py prints now;
the literal reading's first-impact threshold (dock-design --refine) and its figure-4 optimum for
case F's masses (dock-explore fig4) are the numbers the page states.
Usage: check_paper_readings.py SRC BIN WORK"""
import csv
import json
import re
import subprocess
import sys

src, bindir, work = sys.argv[1:4]
doc = open(f"{src}/docs/paper-figures.md").read()
bad = []
table = re.search(r"<!-- paper_readings.py -->\n(.*?)<!-- end -->", doc, re.S)
fresh = subprocess.run([sys.executable, f"{src}/tools/paper_readings.py", f"{bindir}/dock-sim", f"{work}/runs"],
                       check=True, capture_output=True, text=True).stdout
if table is None or table.group(1).strip() != fresh.strip():
    bad.append("the table differs from tools/paper_readings.py's output:\n" + fresh)
# the literal reading's threshold, as the page prints it (4 decimals)
j = json.loads(subprocess.run([f"{bindir}/dock-design", "--refine", "--set", "x1_0=-0.5", "--json"], check=True,
                              capture_output=True, text=True).stdout)
thr = f"{j['refined']['U_first_latch']:.4f}"
if f"**{thr} m/s**" not in doc:
    bad.append(f"the literal first-impact threshold is {thr} m/s, not what the page says")
# figure 4, literal, case F's masses: the best k_f/k_t per k_t, as the page lists them
subprocess.run([f"{bindir}/dock-explore", "fig4", "--set", "x1_0=-0.5", "--m2", "40:40:1", "--m3", "20:20:1",
                "--out", f"{work}/fig4", "--quiet"], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
best = {round(float(r["k_t"])): float(r["k_f_over_k_t"]) for r in csv.DictReader(open(f"{work}/fig4/fig4.csv"))}
said = {300: 0.50, 350: 0.50, 400: 0.44, 450: 0.44, 500: 0.40, 550: 0.37, 600: 0.37}
claim = "0.50 at `k_t` = 300-350 N/m, 0.44 at 400-450, 0.40 at 500 and 0.37 at 550-600"
if claim not in doc:
    bad.append("the page no longer states the figure-4 optimum this test checks")
for kt, r in said.items():
    if round(best.get(kt, float("nan")), 2) != r:
        bad.append(f"figure 4, literal, k_t = {kt}: best k_f/k_t {best.get(kt)}, the page says {r}")
# and the optimum falls as k_t rises
if not all(best[a] >= best[b] for a, b in zip(sorted(best), sorted(best)[1:])):
    bad.append(f"figure 4, literal: the optimum does not fall with k_t: {best}")
for b in bad:
    print("FAIL:", b)
print("ok: docs/paper-figures.md matches fresh runs" if not bad else "")
sys.exit(1 if bad else 0)
