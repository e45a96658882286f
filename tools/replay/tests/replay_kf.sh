#!/bin/sh
# A recording flown with another k_f, replayed to the default controller (k_f = 513.3, the default,
# given with dock-replay --set): exit 1, and the first mismatch it names is the first step where
# the two recordings' ActuatorCommand differ, computed here from the two files with h5py.
# Usage: replay_kf.sh BIN_DIR WORK DOMAIN [K_F_OF_THE_RECORDING]
set -u
bin=$1 work=$2 dom=$3 kf=${4:-700}
. "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work" || exit 1
record "$bin" "$work/rec" "$dom"
record "$bin" "$work/rec_kf" "$dom" --set "k_f=$kf"
replay "$bin" "$work" kf "$dom" dock-impedance "$work/rec_kf" --set k_f=513.3
expected=$(/usr/bin/python3 - "$work/rec/recording.h5" "$work/rec_kf/recording.h5" <<'PY'
import sys, h5py, numpy as np
def commands(path):
    with h5py.File(path, "r") as f:
        t = f["ActuatorCommand"][:]
    t = t[t["refused"] == 0]
    return {int(r["step"]): r for r in t}
a, b = commands(sys.argv[1]), commands(sys.argv[2])
fields = ["F_c_issued", "F_c_applied", "t"]
for k in sorted(set(a) & set(b)):
    if any(a[k][n].tobytes() != b[k][n].tobytes() for n in fields):
        print(k, next(n for n in ["t", "F_c_issued", "F_c_applied"] if a[k][n].tobytes() != b[k][n].tobytes()))
        break
PY
) || { echo "FAIL: h5py cannot compare the recordings"; exit 1; }
[ -n "$expected" ] || { echo "FAIL: the two recordings' ActuatorCommand never differ (k_f = $kf had no effect?)"; exit 1; }
step=${expected% *} field=${expected#* }
echo "the recordings' ActuatorCommand first differ at step $step ($field)"
fail=0
[ "$replay_rc" -eq 1 ] || { echo "FAIL: dock-replay exited $replay_rc, expected 1"; fail=1; }
grep -Eq "^dock-replay: dock-impedance: [0-9]+ steps replayed, first mismatch at step $step: ActuatorCommand\.$field recorded [^ ]+ replayed [^ ]+ \(N\); [1-9][0-9]* mismatch(es)?$" "$work/kf.out" ||
  { echo "FAIL: expected the first mismatch at step $step in ActuatorCommand.$field"; fail=1; }
/usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); m=j["first_mismatch"]; assert m["step"]==int(sys.argv[2]) and m["field"]=="ActuatorCommand."+sys.argv[3] and j["scenario_changed"], j' \
  "$work/kf.json" "$step" "$field" || { echo "FAIL: --json disagrees"; fail=1; }
if [ $fail -ne 0 ]; then tail -n 15 "$work/kf.err" "$work/kf.comp.err"; exit 1; fi
echo "ok: dock-replay names step $step, ActuatorCommand.$field, as the recordings do"
