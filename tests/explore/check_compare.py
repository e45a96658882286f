#!/usr/bin/env python3
"""dock-explore compare against dock-design and dock-sim run on each file alone (issue 15, item 5):
1. a file compared with itself gives identical rows (CSV and JSON, the case index aside);
2. case F beside the other scenarios of scenarios/, with a --set applied to every case (stroke_max
   = 0.3 m: case F FAILS it, the others pass), then with plan = refine (case F flies the refined
   U_cmd): each row's e_I, eq. 28's U_min (printed and anchored) and U_cmd are dock-design --scenario
   FILE --json's, its threshold dock-design --refine's, and its velocity, verdict, contacts, peak loads
   and limits dock-sim --scenario FILE's summary.json (numbers to 2 ulp: cJSON's 15 digits);
3. bad input is refused in one line (no case, --scenario given, a missing file).
Usage: check_compare.py BIN SCENARIOS WORK"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
from study_checks import bad, run  # noqa: E402

bindir, scen, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
EXPLORE, DESIGN, SIM = f"{bindir}/dock-explore", f"{bindir}/dock-design", f"{bindir}/dock-sim"


def compare(name, cases, *sets):
    out = f"{work}/{name}"
    run(EXPLORE, "compare", "--out", out, "--quiet", *sum((["--case", c] for c in cases), []), *sets)
    return list(csv.DictReader(open(f"{out}/compare.csv"))), json.load(open(f"{out}/compare.json"))["cases"]


def same(a, b, what):
    if a is None or b is None:
        if a is not b:
            bad.append(f"{what}: {a} against {b}")
        return
    if isinstance(b, str) or isinstance(a, str):
        if str(a) != str(b):
            bad.append(f"{what}: {a} against {b}")
    elif abs(float(a) - float(b)) > 2 * math.ulp(float(b)):
        bad.append(f"{what}: {a!r} against {b!r}")


# 1. a file against itself
F = f"{scen}/case_F.ini"
rows, cases = compare("self", [F, F])
if {k: v for k, v in rows[0].items() if k != "case"} != {k: v for k, v in rows[1].items() if k != "case"} or cases[0] != cases[1]:
    bad.append(f"case F compared with itself gives two different rows:\n{rows[0]}\n{rows[1]}")
print(f"1. case F beside itself: identical rows ({len(rows[0])} columns)")

# 2. each row against the programs alone
others = sorted(f"{scen}/{f}" for f in os.listdir(scen) if f.endswith(".ini") and f != "case_F.ini")
LOADS = ["F_contact_peak", "F_link_peak", "F_c_peak", "stroke_min", "stroke_max", "link_deflection_min", "link_deflection_max"]
for tag, files, sets in (("limit", [F] + others, ["--set", "stroke_max=0.3"]), ("refine", [F, others[-1]], ["--set", "plan=refine"])):
    rows, cases = compare(tag, files, *sets)
    for k, (f, row, c) in enumerate(zip(files, rows, cases)):
        w = f"{tag} {os.path.basename(f)}"
        d = json.loads(run(DESIGN, "--scenario", f, *sets, "--json").stdout)
        for key, dkey in (("e_I", "e_I"), ("U_min_eq28", "U_min"), ("U_min_anchored", "U_min_anchored"), ("U_cmd_eq28", "U_cmd")):
            same(c[key], d[dkey], f"{w} {key} (dock-design {dkey})")
        ref = json.loads(run(DESIGN, "--scenario", f, *sets, "--refine", "--json").stdout)["refined"]
        same(c["U_first_latch"], ref["U_first_latch"], f"{w} U_first_latch (dock-design --refine)")
        same(c["U_below"], ref["U_below"], f"{w} U_below (dock-design --refine)")
        out = f"{work}/sim_{tag}_{k}"
        run(SIM, "--scenario", f, *sets, "--out", out)
        s = json.load(open(f"{out}/summary.json"))
        same(c["U_flown"], s["U"], f"{w} U flown (dock-sim U)")
        same(c["verdict_at_U_flown"], s["verdict"], f"{w} verdict (dock-sim)")
        same(c["contacts"], s["contacts"], f"{w} contacts (dock-sim)")
        for key in LOADS:
            same(c["loads"][key], s["loads"][key], f"{w} {key} (dock-sim loads)")
        for name, verdict in c["limits"].items():
            same(verdict, s["limits"][name]["verdict"], f"{w} limit {name} (dock-sim)")
        same(c["limits_ok"], s["limits_ok"], f"{w} limits_ok (dock-sim)")
    print(f"2. {tag}: {len(files)} cases ({', '.join(os.path.basename(f) for f in files)}) equal dock-design and dock-sim alone;"
          f" limits {[c['limits_ok'] for c in cases]}, U flown {[round(c['U_flown'], 6) for c in cases]}")

# 3. bad input
for args, text in (([], "compare needs at least one --case FILE"), (["--case", F, "--scenario", F], "--scenario is none of them"),
                   (["--case", f"{work}/none.ini"], f"--case {work}/none.ini:")):
    r = run(EXPLORE, "compare", "--out", f"{work}/bad", *args, status=2)
    lines = r.stderr.strip().splitlines()
    if len(lines) != 1 or text not in lines[0]:
        bad.append(f"compare {' '.join(args)}: expected one line with {text!r}, got {r.stderr.strip()!r}")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
