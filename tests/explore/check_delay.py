#!/usr/bin/env python3
"""dock-explore delay against independent computations (issue 15, item 5):
1. every row's threshold (with --refine's tolerance) is the bracket `dock-design --refine --set
   dt_control=DT --set control_delay_steps=D` finds (2 ulp: dock-design prints cJSON's 15 digits),
   so delay 0 is the nominal threshold at that period;
2. impact 1 begins with E_in = 1/2 (m1 + m2) U^2: before it every spring is at rest and the arm
   applies no force, whatever the delay;
3. the energy balance: with e* = 1 and b_t = 0 nothing dissipates, so impact 1's energy change
   equals the actuator's work over it (|W - dE| < 1e-9 E_in); with e* = 0.8 and b_t = 5 the damping
   takes energy in every row (W - dE > 0);
4. at delay 0 the energy added is 0, and impact 1's energy change is what dock-sim's own run reports:
   the x-axis energy of its trajectory rows just before and just after impact 1, less the actuator's
   work from the contact end to the next row (F_c_applied times the stroke, interpolated at the end's
   instant: within |F| |d''| dt^2 / 8), is the study's to that bound; the verdict at U is dock-sim's;
5. bad periods and delays are refused (exit 2, one line).
Usage: check_delay.py BIN WORK"""
import csv
import json
import math
import shutil
import subprocess
import sys
from study_checks import bad, refine, run  # noqa: E402

bindir, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
EXPLORE, DESIGN, SIM = f"{bindir}/dock-explore", f"{bindir}/dock-design", f"{bindir}/dock-sim"
M1, M2, M3, M4, K_T, L_T = 1500, 40, 20, 2000, 360, 0.5  # case F


def delay(name, *args):
    out = f"{work}/{name}"
    run(EXPLORE, "delay", "--out", out, "--quiet", *args)
    return list(csv.DictReader(open(f"{out}/delay.csv"))), json.load(open(f"{out}/delay.json"))


def near(a, b, ulps=2):
    return abs(a - b) <= ulps * math.ulp(b)


# 1. thresholds
rows, js = delay("coarse", "--tol", "1e-4", "--dt", "0.001,0.002", "--max-delay", "3")
for r in rows:
    want = refine(DESIGN, "--set", f"dt_control={r['dt_control']}", "--set", f"control_delay_steps={r['control_delay_steps']}")
    got = (float(r["U_first_latch"]), float(r["U_below"]))
    if not all(near(g, w) for g, w in zip(got, want)):
        bad.append(f"dt {r['dt_control']} delay {r['control_delay_steps']}: the study has {got}, dock-design --refine {want}")
print(f"1. {len(rows)} thresholds equal dock-design --refine --set dt_control --set control_delay_steps")

# 2. and 3. (e* = 1, b_t = 0): the energy at the onset, and the balance
U = js["U"]
E_in = 0.5 * (M1 + M2) * U * U
for r in rows:
    if abs(float(r["E_in"]) - E_in) > 1e-12 * E_in:
        bad.append(f"dt {r['dt_control']} delay {r['control_delay_steps']}: E_in {r['E_in']}, expected 1/2 (m1 + m2) U^2 = {E_in!r}")
    if abs(float(r["W_actuator"]) - float(r["dE_impact1"])) > 1e-9 * E_in:
        bad.append(f"dt {r['dt_control']} delay {r['control_delay_steps']}: W {r['W_actuator']} != dE {r['dE_impact1']} with nothing damped")
damped, _ = delay("damped", "--set", "e_star=0.8", "--set", "b_t=5", "--dt", "0.001", "--max-delay", "3")
for r in damped:
    if not float(r["dissipated"]) > 0:
        bad.append(f"e* = 0.8, b_t = 5, delay {r['control_delay_steps']}: dissipated {r['dissipated']} J is not > 0")
print(f"2-3. E_in = {E_in:.12g} J in every row; W = dE undamped; damped rows dissipate "
      f"{min(float(r['dissipated']) for r in damped):.4g}..{max(float(r['dissipated']) for r in damped):.4g} J")


# 4. delay 0 against dock-sim's rows
def energy_x(row):
    ke = sum(0.5 * m * float(row[v]) ** 2 for m, v in ((M1, "v1"), (M2, "v2"), (M3, "v3"), (M4, "v4")))
    ext = L_T - (float(row["x4"]) - float(row["x3"]))
    return ke + 0.5 * K_T * ext * ext


for r in rows:
    if r["control_delay_steps"] != "0":
        continue
    dt = float(r["dt_control"])
    if float(r["E_added"]) != 0.0:
        bad.append(f"dt {dt}: the energy added at delay 0 is {r['E_added']}, not 0")
    out = f"{work}/sim_{dt}"
    run(SIM, "--set", f"U={r['U']}", "--set", f"dt_control={r['dt_control']}", "--out", out)
    s = json.load(open(f"{out}/summary.json"))
    traj = list(csv.DictReader(open(f"{out}/trajectory.csv")))
    t0, t1 = s["t_first_contact"], s["t_first_contact_end"]
    before = max((x for x in traj if float(x["t"]) <= t0), key=lambda x: float(x["t"]))
    ia = next(i for i, x in enumerate(traj) if float(x["t"]) >= t1)
    after, held = traj[ia], traj[ia - 1]
    # the actuator's work from the contact end to the next row, x2 - x1 at the end interpolated in the
    # period; interpolation errs by at most |d''| dt^2 / 8 in x2 - x1 (a factor 4 kept for safety)
    d = [float(x["x2"]) - float(x["x1"]) for x in (held, after)]
    rate = [float(x["v2"]) - float(x["v1"]) for x in (held, after)]
    f = (t1 - float(held["t"])) / dt
    W_tail = float(held["F_c_applied"]) * (d[1] - (d[0] + f * (d[1] - d[0])))
    dE_rows = energy_x(after) - energy_x(before) - W_tail
    bound = 4 * abs(float(held["F_c_applied"])) * abs(rate[1] - rate[0]) / dt * dt * dt / 8 + 1e-9
    if abs(dE_rows - float(r["dE_impact1"])) > bound:
        bad.append(f"dt {dt}: dock-sim's rows give dE = {dE_rows:.9g} J across impact 1, the study {r['dE_impact1']} "
                   f"(allowed {bound:.3g} J: the interpolated end of the contact)")
    if s["verdict"] != r["verdict"]:
        bad.append(f"dt {dt}: the verdict at U is {r['verdict']}, dock-sim's {s['verdict']}")
    print(f"4. dt {dt}: dE = {float(r['dE_impact1']):.9g} J, dock-sim's rows {dE_rows:.9g} (within {bound:.2g}), {s['verdict']}")

# 5. bad input
for args, text in ((["--dt", "0"], "--dt '0': expected up to"), (["--dt", "0.001,x"], "--dt '0.001,x'"),
                   (["--max-delay", "-1"], "--max-delay '-1'"), (["--dt", "2"], "dt_control = 2: out of range")):
    r = run(EXPLORE, "delay", "--out", f"{work}/bad", *args, status=2)
    lines = r.stderr.strip().splitlines()
    if len(lines) != 1 or text not in lines[0]:
        bad.append(f"delay {' '.join(args)}: expected one line with {text!r}, got {r.stderr.strip()!r}")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
