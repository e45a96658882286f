#!/usr/bin/env python3
"""The study fixes of issue 15, item 5, each checked from outside (dock-explore, dock-design):
1. --robust with a velocity dispersion plans (it said "around nan" and exited 2);
2. a study with nothing dispersed says so and gives no confidence interval;
3. a dispersion without % says it is absolute, with the parameter's unit;
4. the robust search's draws are not montecarlo's of the same --seed: its JSON names the seed that
   repeats them (the study there gives the search's P exactly), and --seed S itself draws others;
5. the draws do not depend on the order of the --disperse options;
6. every JSON writes a value that is not a finite number as null: no NaN, Infinity, "nan", "inf";
7. the Monte Carlo user limits: a run FAILS stroke_max exactly when its own strokes say so.
Usage: check_study_fixes.py BIN WORK"""
import csv
import json
import shutil
import subprocess
import sys

bindir, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
EXPLORE, DESIGN, SIM = f"{bindir}/dock-explore", f"{bindir}/dock-design", f"{bindir}/dock-sim"
bad = []


def run(*args, ok=True):
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    if ok and r.returncode != 0:
        bad.append(f"{' '.join(args[:3])}... exited {r.returncode}: {r.stderr.strip()[:300]}")
    return r


def no_constant(name):
    raise ValueError(f"JSON constant {name}")


def strict_json(text, what):
    """Parse @p text refusing NaN and Infinity; report any "nan"/"inf" string value too."""
    try:
        j = json.loads(text, parse_constant=no_constant)
    except ValueError as e:
        bad.append(f"{what}: {e}")
        return {}
    stack = [j]
    while stack:
        v = stack.pop()
        if isinstance(v, dict):
            stack += v.values()
        elif isinstance(v, list):
            stack += v
        elif isinstance(v, str) and v.strip().lower() in ("nan", "inf", "-inf", "+inf", "infinity"):
            bad.append(f"{what}: a non-finite number written as the string {v!r}")
    return j


def montecarlo(name, *args):
    out = f"{work}/{name}"
    r = run(EXPLORE, "montecarlo", "--out", out, "--quiet", *args)
    js = strict_json(open(f"{out}/montecarlo.json").read(), f"{name}/montecarlo.json") if r.returncode == 0 else {}
    rows = list(csv.DictReader(open(f"{out}/montecarlo.csv"))) if r.returncode == 0 else []
    return r, js, rows


# 1. a velocity dispersion under --robust
r = run(DESIGN, "--robust", "0.5", "--runs", "20", "--disperse", "U=2%", "--disperse", "k_t=10%", "--json",
        "--threads", "2")
if r.returncode == 0:
    rb = strict_json(r.stdout, "dock-design --robust --json").get("refined", {})
    if not rb.get("found"):
        bad.append(f"--robust with U=2% found no velocity: {rb}")
print(f"1. --robust 0.5 with U=2%: exit {r.returncode}" + (f": {r.stderr.strip()}" if r.returncode else ""))

# 2. nothing dispersed: said, and no interval
for name, args in (("none", []), ("zero", ["--disperse", "k_t=0%"])):
    r, js, _ = montecarlo(name, "--set", "U=0.663", "--runs", "20", *args)
    if "nothing dispersed" not in r.stdout or "CI" in r.stdout:
        bad.append(f"montecarlo {' '.join(args) or 'without --disperse'} prints: {r.stdout.strip()[:300]}")
    if js.get("dispersed") is not False or js.get("probability", {}).get("LATCHED_FIRST_IMPACT", {}).get("ci95_wilson", 0) is not None:
        bad.append(f"{name}/montecarlo.json: dispersed {js.get('dispersed')}, an interval given")
r = run(DESIGN, "--robust", "0.9", "--runs", "5", "--threads", "2")
if "nothing dispersed" not in r.stdout:
    bad.append("dock-design --robust without --disperse does not say that nothing is dispersed")
print("2. nothing dispersed: said by montecarlo and --robust, no interval")

# 3. an absolute dispersion says so
r, js, _ = montecarlo("absolute", "--set", "U=0.663", "--runs", "10", "--disperse", "k_t=10")
if "k_t=uniform:10 N/m (absolute)" not in r.stdout or js.get("dispersions") != ["k_t=uniform:10 N/m (absolute)"]:
    bad.append(f"--disperse k_t=10 is not said to be absolute: {r.stdout.splitlines()[1:2]}, {js.get('dispersions')}")
r = run(DESIGN, "--robust", "0.5", "--runs", "5", "--disperse", "k_t=10", "--threads", "2")
if "k_t=uniform:10 N/m (absolute)" not in r.stdout:
    bad.append("dock-design --robust --disperse k_t=10 does not say it is absolute")
print("3. --disperse k_t=10: 'k_t=uniform:10 N/m (absolute)'")

# 4. the robust search and its Monte Carlo check do not share draws silently
disp = ["--disperse", "k_t=10%", "--disperse", "m3=5%"]
r = run(DESIGN, "--robust", "0.9", "--runs", "100", "--seed", "3", *disp, "--json", "--threads", "2")
rb = strict_json(r.stdout, "--robust --json").get("refined", {}) if r.returncode == 0 else {}
ds = rb.get("draws_seed")
if ds is None or ds == 3:
    bad.append(f"--robust --seed 3 names no seed of its own for its draws: {ds}")
else:
    _, same, rows_same = montecarlo("robust_draws", "--set", f"U={rb['U_first_latch']!r}", "--runs", "100",
                                    "--seed", str(ds), *disp)
    if same["probability"]["LATCHED_FIRST_IMPACT"]["p"] != rb["P_at_U_first"]:
        bad.append(f"montecarlo --seed {ds} does not repeat the search's P {rb['P_at_U_first']}")
    _, other, rows_other = montecarlo("robust_seed", "--set", f"U={rb['U_first_latch']!r}", "--runs", "100",
                                      "--seed", "3", *disp)
    if [r["k_t"] for r in rows_same] == [r["k_t"] for r in rows_other]:
        bad.append("montecarlo --seed 3 draws what the --robust --seed 3 search drew")
    print(f"4. --robust --seed 3: draws of seed {ds} (P {rb['P_at_U_first']} repeated); --seed 3 draws others"
          f" (P {other['probability']['LATCHED_FIRST_IMPACT']['p']})")
if "the search's draws are dock-explore montecarlo's with --seed" not in run(
        DESIGN, "--robust", "0.5", "--runs", "5", "--seed", "3", *disp, "--threads", "2").stdout:
    bad.append("the --robust table does not say which seed repeats its draws")

# 5. the draws do not depend on the order of the --disperse options
a = montecarlo("order_a", "--set", "U=0.663", "--runs", "50", "--disperse", "k_t=10%", "--disperse", "m3=normal:5%")[2]
b = montecarlo("order_b", "--set", "U=0.663", "--runs", "50", "--disperse", "m3=normal:5%", "--disperse", "k_t=10%")[2]
key = lambda rows: [(x["k_t"], x["m3"], x["verdict"]) for x in rows]
if not a or key(a) != key(b):
    bad.append("swapping two --disperse options changes the draws")
print(f"5. --disperse k_t, m3 and m3, k_t: the same {len(a)} draws")

# 6. inf and NaN are null in every JSON: a map (U to be planned), summary.json (no limit given), dock-design
r = run(EXPLORE, "map", "--x", "k_t=300:400:2", "--y", "k_f=400:500:2", "--out", f"{work}/map", "--quiet")
if r.returncode == 0:
    mj = strict_json(open(f"{work}/map/map.json").read(), "map.json")
    if "U" not in mj.get("scenario", {}) or mj["scenario"]["U"] is not None:
        bad.append(f"map.json: the planned U is {mj.get('scenario', {}).get('U')!r}, not null")
r = run(SIM, "--out", f"{work}/sim")
if r.returncode == 0:
    sj = strict_json(open(f"{work}/sim/summary.json").read(), "summary.json")
    if sj.get("parameters", {}).get("U_max", 0) is not None:
        bad.append("summary.json: U_max not given is not null")
strict_json(run(DESIGN, "--json").stdout, "dock-design --json")
print("6. map.json, summary.json, dock-design --json: non-finite values are null")

# 7. Monte Carlo limits against the runs' own strokes
_, js, rows = montecarlo("limits", "--set", "U=0.663", "--runs", "60", "--disperse", "k_t=10%",
                         "--disperse", "U=5%", "--set", "stroke_max=0.5")
L0 = 0.5
fails = [r for r in rows if max(L0 - float(r["stroke_min"]), float(r["stroke_max"]) - L0) > 0.5]
said = [r for r in rows if "stroke_max" in r["limits_failed"].split("+")]
if [r["run"] for r in fails] != [r["run"] for r in said] or js.get("limits", {}).get("stroke_max", {}).get(
        "runs_failing") != len(fails):
    bad.append(f"stroke_max: {len(fails)} runs beyond 0.5 m by their strokes, the study says {len(said)} "
               f"(JSON {js.get('limits', {}).get('stroke_max')})")
if not 0 < len(fails) < len(rows):
    bad.append(f"stroke_max = 0.5: {len(fails)} of {len(rows)} runs fail, the case should split them")
print(f"7. stroke_max = 0.5 m: {len(fails)} of {len(rows)} runs FAIL, as their strokes say")

for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
