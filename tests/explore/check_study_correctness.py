#!/usr/bin/env python3
"""The studies against independent computations (issue 15, item 4), through the programs:
1. Monte Carlo, a dispersion the verdict depends on in a known way: U uniform in [0.613, 0.713]
   around case F's first-impact threshold U* (dock-design --refine: the bracket U_below < U* <=
   U_first). Every run above U_first latches at impact 1, every run below U_below does not, the
   study's 95 % interval is Wilson's (computed here), and the probability (0.713 - U*) / 0.1 lies
   within Wilson's 99.9 % interval (a 95 % one misses the truth in 1 study of 20, seed 5's draws
   among them: a test of one fixed seed must not fail at that rate).
2. fig4's search (grid, then golden section) against a brute-force scan of k_f/k_t in steps of
   0.01, for one point with an interior optimum (the literal reading, k_t = 400, case F's masses):
   the search finds the scan's lowest velocity to 1e-3 m/s, and no scanned k_f beats it by more.
3. --robust P against a Monte Carlo run at its answer: with the seed the search names for its
   draws (draws_seed), the study reproduces the search's P exactly at U_first and at U_below; with
   another seed (other draws), P at U_first is within 3 standard errors of the wanted P.
Usage: check_study_correctness.py BIN WORK"""
import csv
import json
import math
import subprocess
import sys

bindir, work = sys.argv[1:3]
bad = []


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def refine(*sets):
    j = json.loads(run(f"{bindir}/dock-design", "--refine", "--json", *sets))["refined"]
    return j["U_first_latch"], j["U_below"]


def montecarlo(out, *args):
    run(f"{bindir}/dock-explore", "montecarlo", "--out", out, "--quiet", *args)
    return json.load(open(f"{out}/montecarlo.json")), list(csv.DictReader(open(f"{out}/montecarlo.csv")))


# 1. the probability known from the threshold
u_first, u_below = refine()
lo, hi, n = 0.613, 0.713, 2000
js, rows = montecarlo(f"{work}/mc_U", "--set", "U=0.663", "--disperse", "U=0.05", "--runs", str(n), "--seed", "5")
wrong = [r for r in rows if (float(r["U"]) >= u_first) != (r["verdict"] == "LATCHED_FIRST_IMPACT")
         and not u_below < float(r["U"]) < u_first]
if wrong:
    bad.append(f"{len(wrong)} runs disagree with the threshold {u_first:.6f} m/s, e.g. run {wrong[0]['run']}")
p_known = (hi - u_first) / (hi - lo)
first = js["probability"]["LATCHED_FIRST_IMPACT"]
ci = first["ci95_wilson"]


def wilson(k, n, z):
    p, z2 = k / n, z * z
    c = (p + z2 / (2 * n)) / (1 + z2 / n)
    h = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return max(0.0, c - h), min(1.0, c + h)


w95, w999 = wilson(first["count"], n, 1.959963984540054), wilson(first["count"], n, 3.2905267314919255)
if any(abs(a - b) > 1e-12 for a, b in zip(ci, w95)):
    bad.append(f"the study's interval {ci} is not Wilson's 95 % {w95}")
if not w999[0] <= p_known <= w999[1]:
    bad.append(f"P = {first['p']:.4f}, 99.9 % {w999}, does not contain the known {p_known:.4f}")
print(f"1. U uniform in [{lo}, {hi}], threshold {u_first:.6f}: P = {first['p']:.4f} [{ci[0]:.4f}, {ci[1]:.4f}],"
      f" known {p_known:.4f}; runs against the threshold: {len(wrong)} wrong")

# 2. fig4 against a brute-force scan
pt = ["--set", "x1_0=-0.5", "--set", "k_t=400"]
run(f"{bindir}/dock-explore", "fig4", "--set", "x1_0=-0.5", "--kt", "400:400:1", "--m2", "40:40:1", "--m3", "20:20:1",
    "--out", f"{work}/fig4", "--quiet")
f4 = next(csv.DictReader(open(f"{work}/fig4/fig4.csv")))
scan = []
for i in range(25, 101):
    r = i / 100
    scan.append((refine(*pt, "--set", f"k_f={r * 400:.10g}")[0], r))
u_scan, r_scan = min(scan)
u_f4, r_f4 = float(f4["U_first_latch"]), float(f4["k_f_over_k_t"])
if abs(u_f4 - u_scan) > 1e-3:
    bad.append(f"fig4 found U = {u_f4:.5f} at k_f/k_t = {r_f4:.4f}; the scan {u_scan:.5f} at {r_scan:.2f}")
print(f"2. fig4 at k_t = 400 (literal reading): U = {u_f4:.5f} m/s at k_f/k_t = {r_f4:.4f};"
      f" brute-force scan: {u_scan:.5f} at {r_scan:.2f}")

# 3. --robust against Monte Carlo at its answer
disp = ["--disperse", "k_t=10%", "--disperse", "m3=5%"]
runs = 400
rb = json.loads(run(f"{bindir}/dock-design", "--robust", "0.9", "--runs", str(runs), "--seed", "1", *disp,
                    "--json"))["refined"]
for U, P in ((rb["U_first_latch"], rb["P_at_U_first"]), (rb["U_below"], rb["P_at_U_below"])):
    js, _ = montecarlo(f"{work}/mc_robust", "--set", f"U={U!r}", "--runs", str(runs), "--seed", str(rb["draws_seed"]),
                       *disp)
    if js["probability"]["LATCHED_FIRST_IMPACT"]["p"] != P:
        bad.append(f"at U = {U!r}: the search's P = {P}, the study's {js['probability']['LATCHED_FIRST_IMPACT']['p']}")
js, _ = montecarlo(f"{work}/mc_robust2", "--set", f"U={rb['U_first_latch']!r}", "--runs", "2000", "--seed", "2", *disp)
p2 = js["probability"]["LATCHED_FIRST_IMPACT"]["p"]
se = math.sqrt(0.9 * 0.1 / 2000)
if abs(p2 - 0.9) > 3 * se + 1.0 / runs:  # the search's own P moves in steps of 1/runs
    bad.append(f"with other draws P at the robust answer is {p2:.4f}, far from 0.9")
print(f"3. --robust 0.9 ({runs} runs, seed 1): U = {rb['U_first_latch']:.5f} (P = {rb['P_at_U_first']});"
      f" the study at it with the search's draws: the same P; seed 2, 2000 runs: P = {p2:.4f}")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
