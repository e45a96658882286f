#!/bin/sh
# The recorder waits for the command that answers the run's last step: in real time the controller
# answers that one step 400 ms late, after the plant's last row and the monitor's final verdict
# are in (in lockstep the plant's last row waits for that command, so it cannot come after).
# Judged from the recorder's files: recording.json says complete at the last step, and
# recording.h5 has the last step's command. The last step is a lockstep run's (zero force in both:
# the same rows), found first.
# Usage: last_answer.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do echo "---- $f"; tail -n 15 "$f"; done; exit 1; }
flags="--domain $domain --no-plot --set T=0.5 --replace dock-impedance=$tbin/dock-bad-commander"
# shellcheck disable=SC2086
env -u DOCK_BAD_LATE_MS "$bin/dock-launch" $flags --out "$work/clean" >/dev/null 2>"$work/clean.err" || fail "clean run: exit $?"
last=$(($(wc -l <"$work/clean/trajectory.csv") - 2))
[ "$last" -gt 0 ] || fail "the clean run has no rows"
# shellcheck disable=SC2086
DOCK_BAD_LATE_FROM=$last DOCK_BAD_LATE_MS=400 "$bin/dock-launch" $flags --time realtime --out "$work/late" >/dev/null 2>"$work/late.err" ||
  fail "run with the last answer late: exit $?"
/usr/bin/python3 - "$work/late" "$last" <<'PY' || fail "the last step's command is not in the recording"
import json, sys
import h5py
run, last = sys.argv[1], int(sys.argv[2])
j = json.load(open(run + "/recording.json"))
a = j["recording_h5"]["topics"]["ActuatorCommand"]
steps = [int(s) for s in h5py.File(run + "/recording.h5", "r")["ActuatorCommand"]["step"]]
print("last step %d; recording.json: run_end %s, last_step %s, ActuatorCommand received %d missing %d; recording.h5 up to step %d"
      % (last, j["run_end"], j["last_step"], a["received"], a["missing"], max(steps)))
ok = j["run_end"] == "complete" and j["last_step"] == last and max(steps) == last
sys.exit(0 if ok else 1)
PY
echo "ok: the command answering step $last, 400 ms late, was recorded"
