#!/usr/bin/env python3
"""Check dock-plant's real-time end report against its stated bounds and the recorded rows.

Usage: check_realtime_report.py PLANT_STDERR TRAJECTORY_CSV [DT_US]

The report line (docs/lockstep.md) must parse, every figure must be a finite number, and
(bounds in docs/testing.md, "Real time"):
  - periods = recorded rows - 1 (the last row is not integrated);
  - latency p50 <= p99 <= p99.9 <= max, all > 0; p50 below one period (the median command meets
    its deadline);
  - period-start jitter p50 <= p99 <= max, all >= 0, max <= one period (a later start is an overrun);
  - deadline misses fewer than 10 % of the periods (a nominal run here: 0.9 %; the benchmark's 20 s
    at normal scheduling 1.4 %), and within 2 % of the periods (at least 5) of
    the misses seen in the rows: a row k >= 1 whose applied command (cmd_step) is not k - 1;
  - the commands line's "oldest applied N periods" equals the rows' largest k - cmd_step and is
    within its stated bound.
In a sanitized build (DOCK_SANITIZED set: every process several times slower) the two timing
bounds widen: median latency below 5 periods, misses below 90 % of the periods; the others stay.
Exits 0 if all hold, 1 naming each that does not.
"""
import csv
import math
import os
import re
import sys

NUM = r"([-+0-9.eE]+|nan|inf)"
RT = re.compile(r"dock-plant: realtime: (\d+) periods of 1 ms; latency sensor-to-command p50 " + NUM +
                r" us p99 " + NUM + r" us p99\.9 " + NUM + r" us max " + NUM + r" us; deadline misses (\d+); "
                r"period-start jitter p50 " + NUM + r" us p99 " + NUM + r" us max " + NUM + r" us; overruns (\d+)")
CMD = re.compile(r"dock-plant: commands: bound (\d+) periods;.* oldest applied (\d+) periods")


def main():
    err_path, traj_path = sys.argv[1], sys.argv[2]
    dt_us = float(sys.argv[3]) if len(sys.argv) > 3 else 1000.0
    slow = bool(os.environ.get("DOCK_SANITIZED"))
    p50_bound, miss_share = (5 * dt_us, 0.9) if slow else (dt_us, 0.1)
    text = open(err_path, errors="replace").read()
    m = RT.search(text)
    if not m:
        print("FAIL: no parsable real-time report line in " + err_path)
        return 1
    periods, misses, overruns = int(m.group(1)), int(m.group(6)), int(m.group(10))
    lat = [float(m.group(i)) for i in (2, 3, 4, 5)]
    jit = [float(m.group(i)) for i in (7, 8, 9)]
    bad = []
    if not all(math.isfinite(v) for v in lat + jit):
        bad.append(f"a figure is not a finite number: latency {lat}, jitter {jit}")
    if not (0 < lat[0] <= lat[1] <= lat[2] <= lat[3]):
        bad.append(f"latency quantiles out of order or not positive: {lat}")
    if not lat[0] < p50_bound:
        bad.append(f"median latency {lat[0]} us is not below {p50_bound:g} us")
    if not (0 <= jit[0] <= jit[1] <= jit[2] <= dt_us):
        bad.append(f"jitter quantiles out of order or beyond one period: {jit}")

    rows = list(csv.DictReader(open(traj_path)))
    if periods != len(rows) - 1:
        bad.append(f"the report counts {periods} periods, the trajectory has {len(rows)} rows")
    row_misses, oldest = 0, 0
    for k, r in enumerate(rows):
        c = int(r["cmd_step"])
        if k >= 1 and c != k - 1:
            row_misses += 1
        if c >= 0:
            oldest = max(oldest, k - c)
    if not misses < miss_share * periods:
        bad.append(f"{misses} deadline misses in {periods} periods: {miss_share:.0%} or more")
    tol = max(5, 0.02 * periods)
    if abs(misses - row_misses) > tol:
        bad.append(f"the report counts {misses} deadline misses, the rows {row_misses} (tolerance {tol:g})")
    c = CMD.search(text)
    if not c:
        bad.append("no parsable commands line")
    else:
        bound, rep_oldest = int(c.group(1)), int(c.group(2))
        if rep_oldest != oldest:
            bad.append(f"the report's oldest applied command is {rep_oldest} periods, the rows' {oldest}")
        if oldest > bound:
            bad.append(f"a row applied a command {oldest} periods old, beyond the bound of {bound}")
    print(f"real time: {periods} periods, latency p50 {lat[0]} us max {lat[3]} us, jitter max {jit[2]} us, "
          f"deadline misses {misses} (rows: {row_misses}), overruns {overruns}, oldest applied {oldest} periods")
    for b in bad:
        print("FAIL: " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
