#!/bin/sh
# A fresh lockstep recording replayed to a live component of the same build: 0 mismatches, exit 0,
# and the component ends cleanly (the replay disposed its pacing instance).
# Usage: replay_fresh.sh BIN_DIR WORK DOMAIN ROLE
set -u
bin=$1 work=$2 dom=$3 role=$4
. "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work" || exit 1
record "$bin" "$work/rec" "$dom"
replay "$bin" "$work" fresh "$dom" "$role" "$work/rec"
steps=$(/usr/bin/python3 -c 'import h5py,sys; f=h5py.File(sys.argv[1],"r"); print(len(set(f[sys.argv[2]]["step"])))' \
        "$work/rec/recording.h5" "$([ "$role" = dock-impedance ] && echo ProbeSensor || echo LatchSensor)") ||
  { echo "FAIL: h5py cannot read the recording"; exit 1; }
fail=0
[ "$replay_rc" -eq 0 ] || { echo "FAIL: dock-replay exited $replay_rc, expected 0"; fail=1; }
grep -Eq "^dock-replay: $role: $steps steps replayed, 0 mismatches$" "$work/fresh.out" ||
  { echo "FAIL: expected '$role: $steps steps replayed, 0 mismatches'"; fail=1; }
[ "$comp_rc" -eq 0 ] || { echo "FAIL: $role exited $comp_rc, expected 0 (a clean end)"; fail=1; }
/usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["mismatches"]==0 and j["first_mismatch"] is None and j["steps_replayed"]==int(sys.argv[2]), j' \
  "$work/fresh.json" "$steps" || { echo "FAIL: --json disagrees"; fail=1; }
if [ $fail -ne 0 ]; then tail -n 15 "$work/fresh.err" "$work/fresh.comp.err"; exit 1; fi
echo "ok: $role answered all $steps recorded steps bit for bit"
