#!/usr/bin/env bash
# Benchmark dock-sim against the independent SciPy peer (issue 2), side by side in one run.
#
#   bench/bench_sim.sh [U] [N]
#
#   U  approach velocity, default 0.7 (case F latches at the first impact: the run has
#      CONTACT_BEGIN, CONTACT_END and CAPTURE events)
#   N  dock-sim --bench repetitions per timing pass, default 500 (env BENCH_RUNS)
#
# Environment:
#   DOCK_SIM     the simulator to time (default build/bin/dock-sim, built if missing)
#   SCIPY_RUNS   SciPy peer repetitions (default 1; each 20 s run takes seconds)
#   PYTHON       interpreter with SciPy (default /usr/bin/python3)
#
# Steps: (1) build if build/bin/dock-sim is missing; (2) time dock-sim --bench N;
# (3) run bench/scipy_peer.py on the same case; (4) time dock-sim again (the machine is
# shared: the two dock-sim passes bracket the SciPy run and show the noise);
# (5) compare verdicts and CONTACT_BEGIN/CONTACT_END/CAPTURE times to 1e-6 s
# (PASS/FAIL line); (6) print the figures and targets.
#
# Exit status: 0 comparison PASS and both targets met; 1 comparison FAIL;
# 2 comparison PASS but a speed target missed; 3 a program failed or printed no result.
# Every step runs under `timeout`, so the script ends by itself.

set -uo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/.." && pwd)"
cd "$ROOT" || exit 3

U="${1:-0.7}"
N="${2:-${BENCH_RUNS:-500}}"
SCIPY_RUNS="${SCIPY_RUNS:-1}"
PY="${PYTHON:-/usr/bin/python3}"
DEFAULT_SIM="build/bin/dock-sim"
DOCK_SIM="${DOCK_SIM:-$DEFAULT_SIM}"
CASE=(--set T=20 --set settle_time=20 --set "U=$U")

TMP="$(mktemp -d "${TMPDIR:-/tmp}/dock-bench.XXXXXX")" || exit 3
trap 'rm -rf "$TMP"' EXIT

say() { printf '%s\n' "$*"; }

say "== dock-sim vs SciPy peer: case F, T=20 s, settle_time=20 s, U=$U"
say "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/^[^:]*: *//'), load average $(cut -d' ' -f1-3 /proc/loadavg)"

# (1) build
if [ ! -x "$DOCK_SIM" ]; then
  if [ "$DOCK_SIM" != "$DEFAULT_SIM" ]; then
    say "ERROR: DOCK_SIM=$DOCK_SIM is not an executable"; exit 3
  fi
  say "-- building ($DEFAULT_SIM is missing)"
  if ! timeout 1200 cmake -S . -B build >"$TMP/build.log" 2>&1 ||
     ! timeout 1200 cmake --build build -j2 >>"$TMP/build.log" 2>&1; then
    tail -n 30 "$TMP/build.log"; say "ERROR: build failed"; exit 3
  fi
  [ -x "$DOCK_SIM" ] || { say "ERROR: build finished but $DOCK_SIM is missing"; exit 3; }
fi

# (2) and (4): dock-sim, N in-process runs, no files written
run_dock() {  # $1: output file
  say "-- $DOCK_SIM ${CASE[*]} --bench $N"
  if ! timeout 600 "$DOCK_SIM" "${CASE[@]}" --bench "$N" >"$1" 2>"$1.err"; then
    cat "$1.err" "$1" | tail -n 20
    say "ERROR: dock-sim --bench failed (exit above); does this build have --bench yet?"
    return 1
  fi
}

status=0
run_dock "$TMP/dock1.json" || status=3

# (3) SciPy peer, same case
say "-- $PY bench/scipy_peer.py ${CASE[*]} --runs $SCIPY_RUNS"
if ! timeout 900 "$PY" "$HERE/scipy_peer.py" "${CASE[@]}" --runs "$SCIPY_RUNS" >"$TMP/peer.json" 2>"$TMP/peer.err"; then
  tail -n 20 "$TMP/peer.err"; say "ERROR: scipy_peer.py failed"; status=3
fi

if [ "$status" -eq 0 ]; then
  run_dock "$TMP/dock2.json" || status=3
fi

# (5) and (6): compare and report
"$PY" - "$TMP/dock1.json" "$TMP/dock2.json" "$TMP/peer.json" "$status" <<'EOF'
import json, math, os, sys

dock_files, peer_file, status = sys.argv[1:3], sys.argv[3], int(sys.argv[4])
TOL = 1e-6
COMPARED = ("CONTACT_BEGIN", "CONTACT_END", "CAPTURE")
TARGET_RATIO, TARGET_RUN = 500.0, 2e-3


def last_json(path):
    """The last stdout line that is a JSON object (None if there is none)."""
    if not os.path.exists(path):
        return None
    obj = None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("{"):
                try:
                    obj = json.loads(line)
                except ValueError:
                    pass
    return obj


docks = [d for d in (last_json(p) for p in dock_files) if d is not None]
peer = last_json(peer_file)

if peer is not None:
    print(f"SciPy peer: {peer['verdict']}, {peer['runs']} run(s), {peer['seconds']:.3f} s per run "
          f"({peer.get('method', '?')}, rtol 1e-12, atol 1e-14)")
if not docks or peer is None:
    print("FAIL: comparison not made: " + ("no dock-sim result" if not docks else "no SciPy result"))
    sys.exit(3)
for i, d in enumerate(docks):
    if "seconds_per_run" not in d or "verdict" not in d or "events" not in d:
        print(f"FAIL: dock-sim pass {i + 1} printed no {{runs, seconds_per_run, verdict, events}} object: {d}")
        sys.exit(3)

# (5) verdict and event times
dock = docks[0]
problems = []
if dock["verdict"] != peer["verdict"]:
    problems.append(f"verdict dock-sim {dock['verdict']} vs SciPy {peer['verdict']}")
if len(docks) > 1 and (docks[1]["verdict"] != dock["verdict"] or docks[1]["events"] != dock["events"]):
    problems.append("the two dock-sim passes disagree with each other")
ev_d = [e for e in dock["events"] if e["kind"] in COMPARED]
ev_p = [e for e in peer["events"] if e["kind"] in COMPARED]
print(f"{'#':>2}  {'kind':<14}{'dock-sim t [s]':>22}{'SciPy t [s]':>22}{'|diff| [s]':>12}")
worst = 0.0
for i in range(max(len(ev_d), len(ev_p))):
    a = ev_d[i] if i < len(ev_d) else None
    b = ev_p[i] if i < len(ev_p) else None
    kind = (a or b)["kind"]
    ta = f"{a['t']:.12f}" if a else "-"
    tb = f"{b['t']:.12f}" if b else "-"
    diff = ""
    if a and b:
        if a["kind"] != b["kind"]:
            problems.append(f"event {i + 1}: dock-sim {a['kind']} vs SciPy {b['kind']}")
            kind = f"{a['kind']}/{b['kind']}"
        else:
            dt = abs(a["t"] - b["t"])
            worst = max(worst, dt)
            diff = f"{dt:.1e}"
            if not dt <= TOL:
                problems.append(f"event {i + 1} {kind}: |dt| = {dt:.3g} s > {TOL:g} s")
    else:
        problems.append(f"event {i + 1} {kind}: only in {'dock-sim' if a else 'SciPy'}")
    print(f"{i + 1:>2}  {kind:<14}{ta:>22}{tb:>22}{diff:>12}")
if not ev_d:
    problems.append("no contact/capture events to compare")
if problems:
    print("FAIL: dock-sim and SciPy disagree: " + "; ".join(problems))
else:
    print(f"PASS: same verdict ({dock['verdict']}) and {len(ev_d)} event times "
          f"(CONTACT_BEGIN/CONTACT_END/CAPTURE) within {TOL:g} s (worst {worst:.1e} s)")

# (6) figures
secs = [d["seconds_per_run"] for d in docks]
for i, (d, s) in enumerate(zip(docks, secs)):
    label = ("before" if i == 0 else "after") + " SciPy" if len(docks) > 1 else ""
    print(f"dock-sim pass {i + 1} ({label}): {d['runs']} runs, {s * 1e3:.4f} ms per run, "
          f"{1.0 / s:,.0f} simulations per second")
s_dock = max(secs)          # the slower pass: a conservative figure on a noisy machine
s_peer = peer["seconds"]
ratio = s_peer / s_dock
print(f"dock-sim seconds per run : {s_dock:.6g} s (slower of {len(secs)} pass(es))")
print(f"simulations per second   : {1.0 / s_dock:,.0f}")
print(f"SciPy seconds per run    : {s_peer:.6g} s")
print(f"speed ratio SciPy/dock-sim: {ratio:,.0f}x")
ok_ratio, ok_run = ratio >= TARGET_RATIO, s_dock < TARGET_RUN
print(f"target >= {TARGET_RATIO:.0f}x faster than SciPy      : {'MET' if ok_ratio else 'NOT MET'} ({ratio:,.0f}x)")
print(f"target one 20 s case-F run < {TARGET_RUN * 1e3:.0f} ms  : {'MET' if ok_run else 'NOT MET'} ({s_dock * 1e3:.4f} ms)")
if problems:
    sys.exit(1)
if status:
    sys.exit(status)
sys.exit(0 if ok_ratio and ok_run else 2)
EOF
rc=$?
say "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/^[^:]*: *//'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
exit "$rc"
