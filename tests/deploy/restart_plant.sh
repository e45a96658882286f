#!/bin/sh
# A restarted plant is a new run (docs/fault-tolerance.md, "Restarts"): the five components on
# loopback with the avionics role configs, case F guided; 1.5 s into the run (real time; 1500 rows
# in lockstep) dock-plant is killed (SIGKILL) and a new one started 0.2 s later, as an operator or
# a unit's restart would. Judged from outside the processes (exit statuses, the recorder's files):
#   - every other node ends by itself with 1 (the run they were in is over), within 15 s;
#   - recording.json says the run was "interrupted", never "complete";
#   - the old run's files hold that run alone: trajectory.csv rows at strictly increasing t from
#     0, and in recording.h5 each of the plant's topics (PlantTruth and the sensors) has the rows of
#     one writer's participant, in strictly increasing steps (a splice had the new plant's step 0
#     after the old one's step 1607, and two writers).
# Usage: restart_plant.sh SRC BIN WORK DOMAIN MODE
set -u
if [ -z "${DOCK_OWN_NETNS:-}" ]; then
  export DOCK_OWN_NETNS=1
  exec unshare -n sh "$0" "$@"
fi
ip link set lo up || { echo "FAIL: cannot bring up lo in the test's namespace"; exit 1; }
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 MODE=$5
. "$SRC/tests/deploy/lib.sh"
trap stop_all EXIT
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
OUT=$WORK/out
COMMON="--time $MODE --startup-timeout 20 --step-timeout 15"
GNC_FLAGS="--set approach=guided --set T=8"
PLANT_FLAGS=""
rows() { f="$OUT/trajectory.csv.tmp"; [ -f "$f" ] || f="$OUT/trajectory.csv"; [ -f "$f" ] && wc -l <"$f" || echo 0; }
start_stack_loopback
wait_log plant "dock-plant: RUNNING" 30 || die "the plant never started"
i=0
while [ "$(rows)" -lt 1500 ] && [ $i -lt 300 ]; do sleep 0.05; i=$((i + 1)); done
[ "$(rows)" -ge 1500 ] || die "the run never reached row 1500"
kill -KILL "$PID_plant" || die "cannot kill the plant"
echo "killed dock-plant at row $(rows)"
sleep 0.2
start plant plant2 "$BIN/dock-plant" --domain "$DOMAIN" --dds-config "$(role_cfg sim)" $COMMON $PLANT_FLAGS
for c in gnc impedance monitor recorder; do
  wait_exit "$(pid_of $c)" 15 || die "dock-$c did not end within 15 s of the new plant"
  [ "$WAIT_RC" -eq 1 ] || die "dock-$c exited $WAIT_RC, not 1 (its run was over)"
done
[ -f "$OUT/recording.json" ] || die "no recording.json"
/usr/bin/python3 - "$OUT" <<'PY' || die "the old run's files are not that run alone"
import csv, json, sys
import h5py
out = sys.argv[1]
rec = json.load(open(out + "/recording.json"))
assert rec["run_end"] == "interrupted", "run_end %r, not interrupted (%s)" % (rec["run_end"], rec.get("detail"))
t = [float(r["t"]) for r in csv.DictReader(open(out + "/trajectory.csv"))]
assert t and t[0] == 0.0, "trajectory.csv does not begin at t = 0"
assert all(b > a for a, b in zip(t, t[1:])), "trajectory.csv's t is not strictly increasing: rows of two runs"
with h5py.File(out + "/recording.h5", "r") as f:
    for topic in ["PlantTruth", "ProbeSensor", "LatchSensor", "RelNavSensor"]:
        d = f[topic][:]
        writers = {w[:24] for w in d["writer_guid"]}  # hex: the participant's 12 bytes of the GUID
        assert len(writers) == 1, "%s: rows of %d participants" % (topic, len(writers))
        steps = list(d["step"])
        assert all(b > a for a, b in zip(steps, steps[1:])), "%s: steps not strictly increasing" % topic
print("ok: the old run alone: %d rows to t = %.3f s, run_end interrupted (%s); one participant on each plant topic"
      % (len(t), t[-1], rec["detail"]))
PY
grep -h "another participant than this run's" "$WORK"/*.log | head -n 4
echo "ok: a restarted plant is a new run ($MODE): the others ended with 1, the old run's recording interrupted and unspliced"
