#!/usr/bin/env python3
"""The paper's case F under the two readings of its initial conditions, in numbers from dock-sim's
own runs (docs/paper-figures.md; issue 15, item 2):
  contract  every spring at rest at t = 0 (x1_0 = x2_0 - L0, the default)
  literal   eq. 6 with d = x2 - x1 and "all other initial conditions zero": x1(0) = 0, which is
            x1_0 = x2_0 - L0 + 0.3 = -0.5 here (the controller spring starts stretched by 0.3 m)
For each reading and velocity: the verdict and impacts; impact 1 (start, end, the probe's speed
relative to the drogue as it begins); the pawl at the end of impact 1; when the drogue comes back
to the probe (impact 2, after impact 1 began); the capture; and after the capture how long the
actuator force takes to settle within 2 % of its range (the paper's figure 8b says 1.6 s).
Prints one markdown table. Usage: paper_readings.py DOCK_SIM WORK_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys

READINGS = [("contract", []), ("literal", ["--set", "x1_0=-0.5"])]
VELOCITIES = [0.5031, 0.303]


def run(sim, work, name, extra, U):
    out = os.path.join(work, f"{name}_U{U}")
    shutil.rmtree(out, ignore_errors=True)  # this script's own run folder: dock-sim never overwrites one
    # 20 s kept after the capture, so that the actuator force's settling can be seen (3 s by default)
    subprocess.run([sim, "--set", f"U={U}", "--set", "settle_time=20", "--set", "T=40", *extra, "--out", out], check=True,
                   stdout=subprocess.DEVNULL)
    summary = json.load(open(os.path.join(out, "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(out, "trajectory.csv"))))
    return summary, rows


def row_at(rows, t):
    """The last row at or before t (rows every dt from 0)."""
    best = rows[0]
    for r in rows:
        if float(r["t"]) > t:
            break
        best = r
    return best


def settling_after(rows, t0):
    """[s] after t0 until F_c stays within 2 % of its range after t0 (None: not within the run)."""
    after = [(float(r["t"]), float(r["F_c"])) for r in rows if float(r["t"]) >= t0]
    final = after[-1][1]
    band = 0.02 * (max(f for _, f in after) - min(f for _, f in after))
    last_out = max((t for t, f in after if abs(f - final) > band), default=t0)
    return None if after[-1][0] - last_out < 1.0 else last_out - t0


def oscillation_after(rows, t0):
    """The actuator force's swing after t0: [s] period between its first two peaks, and the ratio
    of the second peak to the first (1: undamped). None when it has no two peaks."""
    f = [(float(r["t"]), float(r["F_c"])) for r in rows if float(r["t"]) >= t0]
    peaks = [f[i] for i in range(1, len(f) - 1) if f[i - 1][1] < f[i][1] >= f[i + 1][1] and f[i][1] > 0]
    if len(peaks) < 2:
        return None, None
    return peaks[1][0] - peaks[0][0], peaks[1][1] / peaks[0][1]


def fmt(v, spec=".3f"):
    return "-" if v is None else format(v, spec)


def describe(summary, rows):
    begins = [e["t"] for e in summary["events"] if e["kind"] == "CONTACT_BEGIN"]
    capture = next((e["t"] for e in summary["events"] if e["kind"] == "CAPTURE"), None)
    t1, t1_end = summary["t_first_contact"], summary["t_first_contact_end"]
    end_row = row_at(rows, t1_end) if t1_end is not None else None
    return {
        "verdict": summary["verdict"],
        "impacts": summary["contacts_before_latch"] if summary["latched"] else summary["contacts"],
        "t1": t1,
        "t1_end": t1_end,
        "u_rel": float(row_at(rows, t1)["v2"]) - float(row_at(rows, t1)["v3"]) if t1 is not None else None,
        "y3_end": float(end_row["y3"]) if end_row else None,
        "back": begins[1] - t1 if len(begins) > 1 else None,
        "capture": capture,
        "settle": settling_after(rows, capture) if capture is not None else None,
        "swing": oscillation_after(rows, capture) if capture is not None else (None, None),
    }


def main():
    sim, work = sys.argv[1:3]
    os.makedirs(work, exist_ok=True)
    print("| reading | U [m/s] | verdict | impacts to capture | impact 1 [s] | probe speed at impact 1 [m/s] |"
          " pawl y3 at its end [m] | drogue back after [s] | capture [s] | F_c within 2 % after [s] |"
          " F_c swing after capture: period [s], peak ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for U in VELOCITIES:
        for name, extra in READINGS:
            d = describe(*run(sim, work, name, extra, U))
            print(f"| {name} | {U} | {d['verdict']} | {d['impacts']} | {fmt(d['t1'])}-{fmt(d['t1_end'])} |"
                  f" {fmt(d['u_rel'], '.4f')} | {fmt(d['y3_end'])} | {fmt(d['back'])} | {fmt(d['capture'])} |"
                  f" {fmt(d['settle'], '.2f') if d['settle'] is not None else 'not in 20 s'} |"
                  f" {fmt(d['swing'][0], '.1f')}, {fmt(d['swing'][1], '.2f')} |")


if __name__ == "__main__":
    main()
