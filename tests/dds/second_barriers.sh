#!/bin/sh
# The plant's second barriers reached over DDS with the first one out of the way, judged from the
# recorded rows (trajectory.csv, and recording.h5 for what was on the bus), lockstep:
#   force-limit : the command guard's actuator limit. The first barrier, the plant's sample check,
#                 bounds |F_c| by the same F_c_max as the guard, so no command over DDS reaches the
#                 guard's limit; dock-plant-guard-only (tests/dds/dock_plant_guard_only.c) is
#                 dock-plant with that bound moved to the sanity bound. Its input is the real
#                 controller's commands (220 N at most in dock-sim's case F, more once some are refused);
#                 the plant's --actuator-limit is 150 N.
#                 Control: with no limit of its own (10 kN) it is byte-identical to dock-sim. Then:
#                 the controller did command more than 150 N (recording.h5 ActuatorCommand, the
#                 recorder's check passing it), no row applies more than 150 N (F_c, F_c_applied),
#                 no row applies a command over the limit (cmd_step never names one), the rows of
#                 steps whose own command was within the limit apply it exactly, the plant logged
#                 the guard's REFUSED_VALUE and counted every refusal, and the run completes (a
#                 guard that lets 220 N through has the plant model refuse it and the run fail)
#   duplicate   : the command guard's duplicate rule. The duplicate comes from the obeyed writer
#                 (a second writer is refused before the guard, by the executor's pinning):
#                 dock-bad-commander in the controller's place answers every step with 20 N and,
#                 right after its answer to step 100, sends a second command for step 100 with
#                 50 N, which passes the sample check (F_c_max 100 N) and the pinning; its answer
#                 to step 101 is NaN (refused, so that period holds the newest accepted command).
#                 An accepted duplicate shows in a row whenever it arrives: in step 100's if it is
#                 judged before that period runs, in step 101's (held) if after; no timing premise.
#                 The run must be byte-identical to the same commander's run without the duplicate
#                 (the real controller never sends one, so dock-sim is not the reference), the row
#                 of step 101 hold step 100's first answer (cmd_step 100, 20 N), recording.h5 have
#                 both commands of step 100 (20 N, 50 N) and the plant count one refusal more
# Usage: second_barriers.sh MODE BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
mode=$1 bin=$2 tbin=$3 work=$4 domain=$5
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do echo "---- $f"; tail -n 20 "$f"; done; exit 1; }
rejected() { sed -n 's/.*"rejected_commands":[[:space:]]*\([0-9]*\).*/\1/p' "$1/summary.json"; }
launch() { # NAME FLAGS...: a lockstep run into WORK/NAME
  name=$1; shift
  "$bin/dock-launch" --domain "$domain" --no-plot --out "$work/$name" "$@" >"$work/$name.out" 2>"$work/$name.err" ||
    fail "$name: dock-launch exited $?"
}
case "$mode" in
  force-limit)
    lim=150
    printf '#!/bin/sh\nexec "%s/dock-plant-guard-only" "$@" --actuator-limit %s\n' "$tbin" "$lim" >"$work/plant-$lim"
    chmod +x "$work/plant-$lim"
    "$bin/dock-sim" --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim failed"
    launch control --replace "dock-plant=$tbin/dock-plant-guard-only"
    cmp "$work/sim/trajectory.csv" "$work/control/trajectory.csv" || fail "control: dock-plant-guard-only's run differs from dock-sim's"
    launch limited --replace "dock-plant=$work/plant-$lim"
    grep -q "dock-plant: step [0-9]*: ActuatorCommand of step [0-9]* rejected (REFUSED_VALUE);" "$work/limited.err" ||
      fail "limited: the plant logged no REFUSED_VALUE of the guard alone (with its check passing the command)"
    /usr/bin/python3 - "$work/limited" "$lim" "$(rejected "$work/limited")" <<'PY' || fail "limited: the rows do not show the guard's limit"
import csv, sys
import h5py
run, lim, rejected = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
rows = list(csv.DictReader(open(run + "/trajectory.csv")))
cmd = {int(r["step"]): float(r["F_c_applied"]) for r in h5py.File(run + "/recording.h5", "r")["ActuatorCommand"][:]
       if r["refused"] == 0}
over = sorted(s for s, f in cmd.items() if abs(f) > lim)
assert len(cmd) == len(rows), "%d commands recorded, %d rows" % (len(cmd), len(rows))
assert len(over) >= 10, "the controller commanded more than %g N at %d steps only: the limit is not exercised" % (lim, len(over))
peak = max(abs(float(r[c])) for r in rows for c in ("F_c", "F_c_applied"))
assert peak <= lim, "a row applies %g N, beyond the plant's limit %g N" % (peak, lim)
for k, r in enumerate(rows):
    s = int(r["cmd_step"])
    assert s not in over, "row %d applies the command of step %d, %g N, over the limit" % (k, s, cmd[s])
    if k in cmd and k not in over:
        assert s == k and float(r["F_c_applied"]) == cmd[k], "row %d: cmd_step %d, %s N; its own command %g N is within the limit" % (
            k, s, r["F_c_applied"], cmd[k])
assert rejected >= len(over), "rejected_commands %d, %d commands over the limit" % (rejected, len(over))
print("ok: %d commands over %g N (peak %g N) refused by the guard, none applied; rows peak %g N; %d rejected"
      % (len(over), lim, max(abs(cmd[s]) for s in over), peak, rejected))
PY
    ;;
  duplicate)
    flags="--set F_c_max=100 --set T=0.5 --replace dock-impedance=$tbin/dock-bad-commander"
    # shellcheck disable=SC2086
    DOCK_BAD_CONST=20 DOCK_BAD_NAN_AT=101 launch once $flags
    # shellcheck disable=SC2086
    DOCK_BAD_CONST=20 DOCK_BAD_NAN_AT=101 DOCK_BAD_DUP_AT=100 launch twice $flags
    grep -q "dock-bad-commander: step 100: a second command for step 100" "$work/twice.err" || fail "twice: no duplicate sent"
    cmp "$work/once/trajectory.csv" "$work/twice/trajectory.csv" || fail "the duplicate changed the run: it was applied"
    row=$(sed -n 103p "$work/twice/trajectory.csv" | awk -F, '{ print $16, $14, $18 }') # step 101: cmd_step F_c F_c_applied
    [ "$row" = "100 20 20" ] || fail "the row of step 101 has cmd_step F_c F_c_applied '$row', expected step 100's first answer '100 20 20'"
    n1=$(rejected "$work/once") n2=$(rejected "$work/twice")
    [ "$n2" = $((n1 + 1)) ] || fail "rejected_commands $n2 with the duplicate, $n1 without: the duplicate was not refused once"
    /usr/bin/python3 -c 'import sys, h5py
t = h5py.File(sys.argv[1] + "/recording.h5", "r")["ActuatorCommand"][:]
got = sorted((float(r["F_c_applied"]), int(r["refused"])) for r in t if r["step"] == 100)
sys.exit(0 if got == [(20.0, 0), (50.0, 0)] else "step 100 on the bus: %s, expected 20 N and 50 N, both passing the check" % got)' \
      "$work/twice" || fail "the recorded commands of step 100 are not the answer and its duplicate"
    echo "ok: the duplicate of step 100 (50 N) passed the check and the pinning, the guard refused it: step 101 held the first answer (20 N), the run is the one without it, $n2 refusals ($n1 without)" ;;
  *) fail "unknown mode $mode" ;;
esac
