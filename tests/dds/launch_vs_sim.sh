#!/bin/sh
# dock-launch (over DDS) against dock-sim (in-process) on one scenario.
#
# Usage: launch_vs_sim.sh MODE BIN_DIR WORK DOMAIN [LAUNCH_FLAG]... -- [SCENARIO_FLAG]...
#   MODE  identical: same verdict, byte-identical trajectory.csv and summary.json (lockstep)
#         verdict:   same verdict only, and the plant's real-time report parses, its figures are
#                    within their bounds and agree with the recorded rows (check_realtime_report.py)
# Exits 0 when the checks hold, 1 (saying which) when not.
set -u
mode=$1 bin=$2 work=$3 domain=$4
shift 4
launch_flags=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do launch_flags="$launch_flags $1"; shift; done
[ $# -gt 0 ] && shift
rm -rf "$work" && mkdir -p "$work" || exit 1

"$bin/dock-sim" "$@" --out "$work/sim" >"$work/sim.txt" 2>"$work/sim.err" || { echo "FAIL: dock-sim failed"; cat "$work/sim.err"; exit 1; }
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$domain" --no-plot $launch_flags "$@" --out "$work/dds" >"$work/dds.txt" 2>"$work/dds.err"
rc=$?
if [ $rc -ne 0 ]; then echo "FAIL: dock-launch exited $rc"; cat "$work/dds.err"; exit 1; fi

v_sim=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$work/sim.txt")
v_dds=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$work/dds.txt")
echo "dock-sim: $v_sim, dock-launch: $v_dds"
[ -n "$v_sim" ] && [ "$v_sim" = "$v_dds" ] || { echo "FAIL: verdicts differ"; cat "$work/dds.err"; exit 1; }

case "$mode" in
  identical)
    cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || { echo "FAIL: trajectory.csv differs"; exit 1; }
    cmp "$work/sim/summary.json" "$work/dds/summary.json" || { echo "FAIL: summary.json differs"; exit 1; }
    echo "trajectory.csv and summary.json byte-identical ($(wc -l <"$work/dds/trajectory.csv") lines)"
    ;;
  verdict)
    grep 'dock-plant: realtime:' "$work/dds.err"
    python3 "$(dirname "$0")/check_realtime_report.py" "$work/dds.err" "$work/dds/trajectory.csv" || exit 1
    ;;
  *) echo "launch_vs_sim.sh: unknown mode $mode"; exit 2 ;;
esac
exit 0
