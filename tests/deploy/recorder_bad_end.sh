#!/bin/sh
# The recorder keeps what it received when the run ends badly, and says how it ended.
#   plant-kill: SIGKILL dock-plant in the middle of a real-time run
#   sigterm:    SIGTERM dock-recorder in the middle of a lockstep run (its rows must be the
#               first rows of dock-sim's trajectory, byte for byte)
# In both: trajectory.csv, summary.json and recording.json exist, parse, and name the end
# (run_end), no *.tmp is left, every row is whole, the per-topic gaps are listed.
# Usage: recorder_bad_end.sh SRC BIN WORK DOMAIN MODE
set -u
# In a network namespace of its own (only lo, gone with its last process): no other run on
# this machine can see or disturb this one, whatever its DDS domain.
if [ -z "${DOCK_OWN_NETNS:-}" ]; then
  export DOCK_OWN_NETNS=1
  exec unshare -n sh "$0" "$@"
fi
ip link set lo up || { echo "FAIL: cannot bring up lo in the test's namespace"; exit 1; }
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 MODE=$5
. "$SRC/tests/deploy/lib.sh"
trap stop_all EXIT
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
PLANT_FLAGS=""
case $MODE in
  plant-kill) COMMON="--time realtime --startup-timeout 20 --step-timeout 5"; GNC_FLAGS=""; expect=plant_lost ;;
  sigterm) COMMON="--startup-timeout 20 --step-timeout 5"
           GNC_FLAGS="--set m1=40 --set m2=1500 --set m3=2000 --set m4=20 --set U=0.05"; expect=stopped_by_signal
           # shellcheck disable=SC2086
           "$BIN/dock-sim" $GNC_FLAGS --out "$WORK/sim" >"$WORK/sim.txt" 2>&1 || die "dock-sim failed" ;;
  *) echo "unknown mode $MODE"; exit 2 ;;
esac
start_stack_loopback
wait_log plant "dock-plant: RUNNING" 20 || die "the plant never started"
sleep 1
if [ "$MODE" = plant-kill ]; then
  kill -KILL "$PID_plant"; echo "killed dock-plant 1 s into the run"
else
  kill -TERM "$PID_recorder"; echo "sent SIGTERM to dock-recorder 1 s into the run"
fi
wait_exit "$PID_recorder" 15 || die "the recorder did not end"
echo "dock-recorder exited $WAIT_RC"
# exactly its documented status (common/dock_exit.h): 3 stopped by a signal, 1 the plant lost; any
# other non-zero status (a crash, a sanitizer's 86) is not the end this test provokes
want_rc=1; [ "$MODE" = sigterm ] && want_rc=3
[ "$WAIT_RC" -eq "$want_rc" ] || die "the recorder exited $WAIT_RC, expected $want_rc"
grep "dock-recorder: wrote" "$WORK/recorder.log" || die "the recorder wrote no files"
out=$WORK/out
for f in trajectory.csv summary.json recording.json; do [ -s "$out/$f" ] || die "no $out/$f"; done
leftover=$(ls "$out" | grep '\.tmp$')
[ -z "$leftover" ] || die "temporary files left: $leftover"
python3 - "$out" "$expect" <<'PY' || die "the files do not say what happened"
import json, sys
out, expect = sys.argv[1], sys.argv[2]
rec = json.load(open(out + "/recording.json"))
summ = json.load(open(out + "/summary.json"))
rows = open(out + "/trajectory.csv").read().split("\n")
assert rows[-1] == "", "the trajectory does not end with a whole line"
rows = rows[1:-1]
assert all(r.count(",") == 17 for r in rows), "a row is not whole"
assert rec["run_end"] == expect, "run_end %s, expected %s" % (rec["run_end"], expect)
assert summ["run_end"] == expect and summ["verdict_final"] is False, "summary.json does not say how the run ended"
assert rec["rows"] == len(rows) > 100, "rows %d in recording.json, %d in the file" % (rec["rows"], len(rows))
m = rec["missing_samples"]
assert m["PlantTruth"]["missing"] == 0, "rows missing"
assert set(m) == {"PlantTruth", "LatchStatus"} and "ranges" in m["LatchStatus"]
print("run_end %s: %d rows, LatchStatus received %d, missing %d; summary verdict %s (not final)" %
      (rec["run_end"], len(rows), m["LatchStatus"]["received"], m["LatchStatus"]["missing"], summ["verdict"]))
PY
if [ "$MODE" = sigterm ]; then
  n=$(wc -l <"$out/trajectory.csv")
  head -n "$n" "$WORK/sim/trajectory.csv" | cmp - "$out/trajectory.csv" || die "the rows are not dock-sim's first rows"
  echo "the $((n - 1)) rows recorded are dock-sim's first $((n - 1)), byte for byte"
fi
echo "ok: $MODE: the rows received are kept, the summary says how the run ended"
