#!/usr/bin/env python3
"""dock-design --robust P plans above --refine: under dispersion the velocity that latches at
impact 1 with probability >= P must exceed the nominal lowest first-impact latch velocity.

Usage: check_robust_above_refine.py DESIGN [ROBUST_FLAG]...
Checks (docs/testing.md): both searches found a velocity; robust U_first > refine U_first;
P_at_U_first >= P_wanted > P_at_U_below with U_below < U_first (the bracket of the bisection);
U_cmd = U_margin x U_first for both. Exits 0 if they hold, 1 naming what does not.
"""
import json
import subprocess
import sys


def design(*args):
    r = subprocess.run([sys.argv[1], *args, "--json"], capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        sys.exit(f"FAIL: dock-design {' '.join(args)} exited {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout)


nominal = design("--refine")
robust = design("--robust", *sys.argv[2:])
n, r = nominal["refined"], robust["refined"]
print(f"refine: U_first {n['U_first_latch']:.6f} m/s; robust: U_first {r['U_first_latch']:.6f} m/s "
      f"(P {r['P_at_U_first']} >= {r['P_wanted']}; below {r['U_below']:.6f} m/s P {r['P_at_U_below']})")
bad = []
if not (n["found"] and r["found"]):
    bad.append("a search found no velocity")
elif not r["U_first_latch"] > n["U_first_latch"]:
    bad.append("the robust velocity is not above the nominal one")
if not r["P_at_U_first"] >= r["P_wanted"] > r["P_at_U_below"]:
    bad.append("the probabilities do not bracket P_wanted")
if not r["U_below"] < r["U_first_latch"]:
    bad.append("U_below is not below U_first")
for name, d in (("refine", nominal), ("robust", robust)):
    want = d["U_margin"] * d["refined"]["U_first_latch"]
    if abs(d["refined"]["U_cmd"] - want) > 1e-12 * want:
        bad.append(f"{name}: U_cmd {d['refined']['U_cmd']} is not U_margin x U_first = {want}")
for b in bad:
    print("FAIL: " + b)
sys.exit(1 if bad else 0)
