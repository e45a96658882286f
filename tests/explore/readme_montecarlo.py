#!/usr/bin/env python3
"""The README's Monte Carlo figures (case F, 1000 runs, seed 1) re-run and compared: every row of
its table (U, P(first-impact latch), the Wilson interval) and its --robust 0.9 sentence, to the
digits printed. Usage: readme_montecarlo.py README EXPLORE DESIGN WORK"""
import json
import re
import subprocess
import sys

readme, explore, design, work = sys.argv[1:5]
DISP = ["--disperse", "k_t=10%", "--disperse", "k_ty=10%", "--disperse", "m1=5%", "--disperse", "m2=5%",
        "--disperse", "m3=5%", "--disperse", "m4=5%"]
text = open(readme).read()
rows = re.findall(r"^\| (0\.\d{4}) \| [^|]* \| (\d\.\d{3}) \| \[(\d\.\d{3}), (\d\.\d{3})\]", text, re.M)
robust = re.search(r"--robust 0\.9 --runs 1000` \(same dispersions\): U = (\d\.\d{4}) m/s \(P = (\d\.\d{3})\),\s+"
                   r"U_cmd = (\d\.\d{4}) m/s", text)
if len(rows) != 3 or robust is None:
    sys.exit(f"FAIL: the README's Monte Carlo table ({len(rows)} rows of 3) or --robust sentence not found")
bad = 0
for U, P, lo, hi in rows:
    out = f"{work}/mc_{U}"
    subprocess.run([explore, "montecarlo", "--set", f"U={U}", "--runs", "1000", "--seed", "1", *DISP, "--out", out,
                    "--quiet"], check=True, stdout=subprocess.DEVNULL)
    first = json.load(open(f"{out}/montecarlo.json"))["probability"]["LATCHED_FIRST_IMPACT"]
    seen = (f"{first['p']:.3f}", f"{first['ci95_wilson'][0]:.3f}", f"{first['ci95_wilson'][1]:.3f}")
    ok = seen == (P, lo, hi)
    bad += not ok
    print(f"{'ok' if ok else 'FAIL'}: U = {U}: README P = {P} [{lo}, {hi}], run {seen[0]} [{seen[1]}, {seen[2]}]")
r = subprocess.run([design, "--robust", "0.9", "--runs", "1000", *DISP, "--json"], check=True, capture_output=True,
                   text=True)
j = json.loads(r.stdout)
rb = j["refined"]
seen = (f"{rb['U_first_latch']:.4f}", f"{rb['P_at_U_first']:.3f}", f"{rb['U_cmd']:.4f}")
ok = seen == robust.groups()
bad += not ok
print(f"{'ok' if ok else 'FAIL'}: --robust 0.9: README U = {robust[1]} (P = {robust[2]}), U_cmd = {robust[3]};"
      f" run {seen[0]} (P = {seen[1]}), U_cmd = {seen[2]}")
sys.exit(1 if bad else 0)
