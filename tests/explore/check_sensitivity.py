#!/usr/bin/env python3
"""dock-explore sensitivity against dock-design --refine run alone (issue 15, item 5):
1. with --refine's tolerance (1e-4 m/s), the nominal entry is the bracket dock-design --refine finds,
   and every entry is the bracket `dock-design --refine --set NAME=VALUE` finds for its value, bit for
   bit (K_i, e_star, b_t from 5 N s/m, control_delay_steps, dt_control, k_ty; dock-design --json
   prints cJSON's 15 digits, which can read back 1 ulp off: 2 ulp allowed, as the map test does);
2. with the default tolerance (1e-6) the nominal bracket lies inside --refine's coarse one (the same
   scan, a longer bisection: its brackets nest);
3. a parameter that provably does not enter the threshold (U_margin scales U_cmd only, U_max is a
   limit the run does not read) and a zero step (--step 0%) change it by exactly 0;
4. a value outside the parameter's range (e_star = 1.1) is an entry that says why, not a failure;
5. a second study into the same folder is refused (exit 2, one line) and leaves the files as they were.
Usage: check_sensitivity.py BIN WORK"""
import csv
import json
import math
import shutil
import subprocess
import sys
from study_checks import bad, refine, run  # noqa: E402

bindir, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
EXPLORE, DESIGN = f"{bindir}/dock-explore", f"{bindir}/dock-design"


def sensitivity(name, *args):
    out = f"{work}/{name}"
    run(EXPLORE, "sensitivity", "--out", out, "--quiet", *args)
    rows = list(csv.DictReader(open(f"{out}/sensitivity.csv")))
    return out, rows, json.load(open(f"{out}/sensitivity.json"))


# 1. every entry is dock-design --refine's threshold for its value (the same search, the same tol)
base = ["--set", "b_t=5"]
_, rows, _ = sensitivity("coarse", "--tol", "1e-4", *base, "--vary", "K_i", "--vary", "e_star", "--vary", "b_t",
                         "--vary", "control_delay_steps", "--vary", "dt_control", "--vary", "k_ty=3")
checked = 0
for r in rows:
    sets = list(base)
    if r["level"] != "nominal":
        if r["found"] != "1":
            continue
        sets += ["--set", f"{r['parameter']}={r['value']}"]
    want = refine(DESIGN, *sets)
    got = (float(r["U_first_latch"]), float(r["U_below"]))
    checked += 1
    if any(abs(g - w) > 2 * math.ulp(w) for g, w in zip(got, want)):
        bad.append(f"{r['parameter']} {r['level']} = {r['value']}: the study has {got}, dock-design --refine {want}")
    if r["level"] != "nominal" and float(r["change"]) != got[0] - float(rows[0]["U_first_latch"]):
        bad.append(f"{r['parameter']} {r['level']}: change {r['change']} is not U* - nominal U*")
print(f"1. {checked} entries equal dock-design --refine --set NAME=VALUE (to 2 ulp)")

# 2. the fine bracket nests in the coarse one
u_first_c, u_below_c = refine(DESIGN)
out_fine, rows, js = sensitivity("fine")
fine = (js["nominal"]["U_first_latch"], js["nominal"]["U_below"])
if not (u_below_c <= fine[1] < fine[0] <= u_first_c and fine[0] - fine[1] <= 1e-6):
    bad.append(f"the 1e-6 bracket {fine} is not inside --refine's {u_below_c, u_first_c}")
print(f"2. nominal U* = {fine[0]:.7f} m/s (1e-6 bracket) inside --refine's [{u_below_c:.6f}, {u_first_c:.6f}]")

# 3. zero changes: parameters that do not enter, and a zero step
_, rows, _ = sensitivity("inert", "--set", "U_max=2", "--set", "U_margin=1.5", "--vary", "U_margin=0.4", "--vary", "U_max")
_, rows0, _ = sensitivity("zero", "--step", "0%")
for r in [(r, rows[0]) for r in rows[1:]] + [(r, rows0[0]) for r in rows0[1:]]:
    r, nominal = r
    if r["found"] != "1" or float(r["change"]) != 0.0 or r["U_first_latch"] != nominal["U_first_latch"]:
        bad.append(f"{r['parameter']} {r['level']} = {r['value']}: change {r['change']}, expected exactly 0")
print(f"3. U_margin, U_max and a 0 % step: {len(rows) - 1 + len(rows0) - 1} entries, every change 0")

# 4. e_star = 1.1 is outside (0, 1]: an entry that says so
e_up = next(e for e in js["parameters"] if e["name"] == "e_star")["up"]
if e_up["valid"] or "out of range" not in e_up.get("why", "") or e_up["U_first_latch"] is not None:
    bad.append(f"e_star up (1.1) should be an invalid entry saying why: {e_up}")

# 5. never overwritten
before = open(f"{out_fine}/sensitivity.csv").read()
r = run(EXPLORE, "sensitivity", "--out", out_fine, "--quiet", "--step", "5%", status=2)
lines = r.stderr.strip().splitlines()
if len(lines) != 1 or "refused, never overwritten" not in lines[0] or open(f"{out_fine}/sensitivity.csv").read() != before:
    bad.append(f"a second study into {out_fine} was not refused in one line with the files kept: {r.stderr.strip()}")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
