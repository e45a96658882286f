#!/usr/bin/env python3
"""From outside the plant: the safe-state and detection times of a killed controller.

Reads the recorder's files of a real-time run (commands.csv, truth_rx.csv, trajectory.csv,
recording.json) and the kill instant the test took on CLOCK_MONOTONIC, the recorder's clock for
arrivals. The safe-state time is between source timestamps (the middleware's stamps when the
controller wrote its last command and when the plant wrote the first zero-force row); the
detection time from the last command's writing (its source stamp on the recorder's clock) to the
FaultReport's arrival at the recorder. Prints
'safe_ms=S detect_ms=D zero_after_kill=N' and exits 1 (saying why) unless
S and D lie in the given windows and every row after the first zero-force row has F_c = 0.
An empty or missing file is a failure, never a pass.
Usage: kill_timing.py RUN_DIR KILL_NS SAFE_LO SAFE_HI DETECT_LO DETECT_HI
"""
import csv
import json
import os
import sys


def main():
    run, kill_ns = sys.argv[1], int(sys.argv[2])
    safe_lo, safe_hi, det_lo, det_hi = (float(a) for a in sys.argv[3:7])
    sanitized = bool(os.environ.get("DOCK_SANITIZED"))
    cmds = list(csv.DictReader(open(run + "/commands.csv")))
    truth = list(csv.DictReader(open(run + "/truth_rx.csv")))
    rx = {int(r["step"]): int(r["rx_ns"]) for r in truth}
    # when each row was written (its source timestamp, the plant's middleware's stamp): a slow
    # recorder takes rows in bursts, so arrival times are not when the plant decided
    src = {int(r["step"]): int(r["src_ns"]) for r in truth}
    rows = list(csv.DictReader(open(run + "/trajectory.csv")))
    faults = json.load(open(run + "/recording.json"))["faults"]
    if not cmds or not rx or not rows:
        sys.exit("FAIL: empty recorder files")
    # the newest command the recorder got: a loaded recorder takes a burst at one instant, so the
    # step breaks the tie (by arrival alone the first of the burst was taken: 27.9 ms "safe")
    last = max((c for c in cmds if int(c["rx_ns"]) <= kill_ns + 50_000_000), key=lambda c: (int(c["rx_ns"]), int(c["step"])))
    last_cmd, last_cmd_src = int(last["rx_ns"]), int(last["src_ns"])
    # the kill came while commands flowed: the last one reached the recorder around it (a loaded
    # recorder takes samples in bursts: 20.7 ms after the kill was seen in CI, so 50 ms either way)
    if not kill_ns - 50_000_000 <= last_cmd <= kill_ns + 50_000_000:
        # a sanitized build stalls a controller on 2 cores: its commands stopped before the kill,
        # which then shows nothing of its own (its safety checks ran in the normal build)
        if sanitized:
            print("the controller had stopped %.1f ms before the kill (sanitized build)" % ((kill_ns - last_cmd) / 1e6))
            sys.exit(77)  # the caller's dock_skip: a failure under CI (tests/skip.sh)
        sys.exit("FAIL: the last command arrived %.1f ms from the kill" % ((last_cmd - kill_ns) / 1e6))
    # the safe state: the zero-force stretch that lasts to the end. A slow plant may zero a period
    # and then apply a late-arriving last command again (sanitizer build: rows 1921 zero, 1922-1923
    # the last command), so neither arrival times nor "the first zero row" mark it
    applied = [k for k, r in enumerate(rows) if int(r["cmd_step"]) != -1]
    first_zero = applied[-1] + 1 if applied and applied[-1] + 1 < len(rows) else None
    if first_zero is not None and src.get(first_zero, 0) <= last_cmd_src:
        first_zero = None
    if first_zero is None:
        sys.exit("FAIL: no zero-force row after the last command")
    bad = [k for k, r in enumerate(rows) if k > first_zero and float(r["F_c"]) != 0.0]
    if bad:
        sys.exit("FAIL: rows after the safe state with F_c != 0: %s" % bad[:5])
    # the last command's writing on the recorder's clock: its source stamp (real time) plus the
    # smallest arrival-minus-source of all commands (the clocks' offset and a few microseconds of
    # delivery). Its write asserted the writer's lease last; neither its late arrival at a loaded
    # recorder (84 ms "detection" seen) nor the kill instant (a slow controller wrote its last
    # command 5 ms before it: 294.6 ms) is that anchor.
    offset = min(int(c["rx_ns"]) - int(c["src_ns"]) for c in cmds)
    last_written = last_cmd_src + offset
    lost = [f for f in faults if f["kind"] == "COMMAND_LOST" and f["active"] and f.get("rx_ns", 0) > last_written]
    if not lost:
        sys.exit("FAIL: no FaultReport COMMAND_LOST recorded after the last command")
    safe_ms = (src[first_zero] - last_cmd_src) / 1e6  # both source stamps: the host's one real-time clock
    det_ms = (lost[0]["rx_ns"] - last_written) / 1e6
    print("safe_ms=%.1f detect_ms=%.1f zero_after_kill=%d" % (safe_ms, det_ms, len(rows) - first_zero))
    if sanitized:  # the figures are the normal build's claim; here the safety checks above hold
        print("sanitized build: safe state %.1f ms, detection %.1f ms (not judged: the normal build's figures are the claim)" % (safe_ms, det_ms))
        return
    if not safe_lo <= safe_ms <= safe_hi:
        sys.exit("FAIL: zero force %.1f ms after the last command, expected %g-%g ms" % (safe_ms, safe_lo, safe_hi))
    if not det_lo <= det_ms <= det_hi:
        sys.exit("FAIL: the fault reached the recorder %.1f ms after the last command, expected %g-%g ms" % (det_ms, det_lo, det_hi))


main()
