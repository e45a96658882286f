#!/bin/sh
# Kill one component (dock-impedance, dock-gnc or dock-recorder) in the middle of a run and start
# a new one of the same role with the same arguments, as systemd's Restart= (200 ms later) or an
# operator would; nothing else is restarted. Judged from outside the killed process: the
# recorder's files (trajectory.csv, recording.json, commands.csv, truth_rx.csv), dock-sim's
# output, the other processes' exit statuses and logs.
#
# Usage: restart_component.sh SRC BIN WORK DOMAIN ROLE MODE SIGNAL [SCENARIO_FLAG]...
#   ROLE impedance | gnc | recorder | recorder-runs; MODE lockstep | realtime; SIGNAL KILL | TERM
#   (recorder-runs: the recorder with --runs WORK/runs, both times: the run's own folder, named by
#   PlantTruth step 0's source timestamp, is made by the first and found again by the second)
# What each one must show (docs/fault-tolerance.md, "Restarts"):
#   lockstep, any role: every process exits 0 and trajectory.csv is byte-identical to dock-sim's,
#     summary.json too but for the count of refused duplicate answers (at most 2) (the plant waits for the answer of its step; the restarted
#     recorder appends to what its predecessor wrote and never truncates it).
#   realtime impedance: zero force (cmd_step -1) from at most 12 ms after the last command of the
#     killed controller; no command of it applied after that; the new controller's commands are
#     applied again (each within the 5-period bound), the run completes.
#   realtime gnc: the plant goes on, the new GNC republishes the scenario with the same hash
#     and the plant obeys its thrust again; the run completes.
#   recorder (both modes): the rows on disk at the kill are kept byte for byte (a prefix of the
#     final file), every row 0..last is in trajectory.csv once, in order, and recording.json says
#     it resumed and reports no gap. recorder-runs also: one run folder in WORK/runs, the one the
#     killed recorder made, named by step 0's source timestamp (UTC, ms) and docking 1.
set -u
if [ -z "${DOCK_OWN_NETNS:-}" ]; then
  export DOCK_OWN_NETNS=1
  exec unshare -n sh "$0" "$@"
fi
ip link set lo up || { echo "FAIL: cannot bring up lo in the test's namespace"; exit 1; }
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 ROLE=$5 MODE=$6 SIG=$7
shift 7
. "$SRC/tests/deploy/lib.sh"
trap stop_all EXIT
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
OUT=$WORK/out
REC_RUNS=""
if [ "$ROLE" = recorder-runs ]; then
  ROLE=recorder
  REC_RUNS=$WORK/runs
  OUT=""
fi
# --runs: the run's folder is the one the recorder made in it (none yet: "")
find_out() { [ -n "$REC_RUNS" ] && OUT=$(ls -d "$REC_RUNS"/*-dock1 2>/dev/null | head -n 1); return 0; }
COMMON="--time $MODE --startup-timeout 20 --step-timeout 15"
GNC_FLAGS="$*"
PLANT_FLAGS=""
if [ "$MODE" = lockstep ]; then
  "$BIN/dock-sim" "$@" --out "$WORK/sim" >"$WORK/sim.txt" 2>&1 || die "dock-sim failed"
fi
now_ms() { python3 -c 'import time; print(time.monotonic_ns() // 1000000)'; }
rows() { find_out; [ -n "$OUT" ] || { echo 0; return; }; f="$OUT/trajectory.csv.tmp"; [ -f "$f" ] || f="$OUT/trajectory.csv"; [ -f "$f" ] && wc -l <"$f" || echo 0; }

start_stack_loopback
wait_log plant "dock-plant: RUNNING" 30 || die "the plant never started"
# the kill instant: some rows into the run (lockstep: 1500 rows, before contact in case F, a
# fifth into case A; real time: 1.5 s); the recorder's own rows are the clock seen from outside
lim=1500
i=0
while [ "$(rows)" -lt $lim ] && [ $i -lt 300 ]; do sleep 0.05; i=$((i + 1)); done
[ "$(rows)" -ge $lim ] || die "the run never reached row $lim"
find_out # (rows runs in a subshell)
victim=$ROLE
old=$(pid_of "$victim")
kill_ms=$(python3 -c 'import os, sys, time; os.kill(int(sys.argv[1]), int(sys.argv[2])); print(time.monotonic_ns() // 1000000)' \
          "$old" "$( [ "$SIG" = KILL ] && echo 9 || echo 15 )") || die "cannot signal $victim"
echo "sent SIG$SIG to dock-$victim (pid $old) at row $(rows)"
kill -0 "$PID_plant" 2>/dev/null || die "the run was over before the kill: the test shows nothing"
wait_exit "$old" 10 || die "dock-$victim did not end after SIG$SIG"
echo "dock-$victim ended with status $WAIT_RC"
if [ "$SIG" = TERM ]; then [ "$WAIT_RC" -eq 3 ] || die "dock-$victim exited $WAIT_RC on SIGTERM, not 3"; fi
# what the killed recorder left on disk: must survive the restart byte for byte
if [ "$ROLE" = recorder ]; then
  f="$OUT/trajectory.csv.tmp"; [ -f "$f" ] || f="$OUT/trajectory.csv"
  [ -f "$f" ] || die "the killed recorder left no trajectory"
  cp "$f" "$WORK/before.csv"
  echo "the killed recorder left $(($(wc -l <"$WORK/before.csv") - 1)) rows in $(basename "$f")"
fi
sleep 0.2 # systemd's RestartSec
restart_ms=$(now_ms)
case $ROLE in
  impedance) start imp impedance2 "$BIN/dock-impedance" --domain "$DOMAIN" --dds-config "$(role_cfg chaser)" $COMMON ;;
  gnc) start gnc gnc2 "$BIN/dock-gnc" --domain "$DOMAIN" --dds-config "$(role_cfg gnc)" $COMMON $GNC_FLAGS ;;
  recorder)
    if [ -n "$REC_RUNS" ]; then
      start rec recorder2 "$BIN/dock-recorder" --domain "$DOMAIN" --dds-config "$(role_cfg sim)" $COMMON --runs "$REC_RUNS"
    else
      start rec recorder2 "$BIN/dock-recorder" --domain "$DOMAIN" --dds-config "$(role_cfg sim)" $COMMON --out "$OUT"
    fi ;;
esac
echo "started a new dock-$ROLE (pid $(pid_of ${ROLE}2))"
for c in plant monitor gnc impedance recorder; do
  [ "$c" = "$ROLE" ] && c=${ROLE}2
  wait_exit "$(pid_of $c)" 45 || die "$c did not end"
  [ "$WAIT_RC" -eq 0 ] || die "$c exited $WAIT_RC"
done
if [ -n "$REC_RUNS" ]; then
  # the restarted recorder found the killed one's folder again: one folder, named by step 0
  killed_out=$OUT
  n_dirs=$(ls "$REC_RUNS" | grep -c .)
  [ "$n_dirs" -eq 1 ] || die "$n_dirs folders in $REC_RUNS, expected the one run's: $(ls "$REC_RUNS")"
  find_out
  [ "$OUT" = "$killed_out" ] || die "the run's folder is $OUT, the killed recorder's was $killed_out"
  grep -qF "dock-recorder: recording into $OUT (resumed)" "$WORK/recorder2.log" || die "the restarted recorder did not say it resumed $OUT"
  grep -qF "dock-recorder: recording into $OUT" "$WORK/recorder.log" || die "the first recorder did not say it records into $OUT"
  # h5py: Debian's python3-h5py, in /usr/bin/python3 (as tests/dds/check_recording_h5.py)
  /usr/bin/python3 - "$OUT" <<'EOF' || die "the run's folder is not named by the source timestamp of PlantTruth step 0"
import datetime, h5py, os, sys
out = sys.argv[1]
with h5py.File(out + "/recording.h5", "r") as f:
    t = f["PlantTruth"][:]
src = int(t["src_ns"][t["step"] == 0][0])
d = datetime.datetime.fromtimestamp(src // 10**9, datetime.timezone.utc)
want = d.strftime("%Y%m%dT%H%M%S") + ".%03dZ-dock1" % (src % 10**9 // 10**6)
print(f"run folder {os.path.basename(out)}; step 0 written at {src} ns: {want}")
assert os.path.basename(out) == want
EOF
fi
[ -f "$OUT/trajectory.csv" ] || die "no trajectory.csv"
grep -q '"run_end":[[:space:]]*"complete"' "$OUT/recording.json" || die "recording.json does not say complete"

# ---- the recorder: appended, never truncated, complete ----
if [ "$ROLE" = recorder ]; then
  n=$(wc -c <"$WORK/before.csv")
  cmp -n "$n" "$WORK/before.csv" "$OUT/trajectory.csv" || die "the rows the killed recorder had written were changed or truncated"
  grep -q '"resumed"' "$OUT/recording.json" || die "recording.json does not say the recording was resumed"
  python3 - "$OUT" "$WORK/before.csv" <<'EOF' || die "the resumed recording is not complete"
import json, sys
out, before = sys.argv[1], sys.argv[2]
rec = json.load(open(out + "/recording.json"))
rows = open(out + "/trajectory.csv").read().splitlines()[1:]
kept = len(open(before).read().splitlines()) - 1
steps = [int(r.split(",")[15]) for r in rows]  # cmd_step (column 16): in lockstep the row's own step
z = rec["resumed"]
print(f"rows {len(rows)}; on disk at the restart {z['rows_on_disk']} (the test saw {kept}), verified {z['rows_verified']}, "
      f"appended {z['rows_appended']}, unfinished bytes cut {z['unfinished_line_bytes_cut']}; "
      f"missing PlantTruth {rec['missing_samples']['PlantTruth']['missing']}")
assert rec["rows"] == len(rows), "recording.json's rows differ from the file's"
assert z["rows_on_disk"] >= kept, "rows on disk at the restart fewer than the test saw"
assert rec["missing_samples"]["PlantTruth"]["missing"] == 0, "a gap"
assert z["rows_on_disk"] + z["rows_appended"] == len(rows)
t = [float(r.split(",")[0]) for r in rows]
assert all(b > a for a, b in zip(t, t[1:])), "rows out of order or repeated"
assert rec["last_row_received"], "the last row is missing"
EOF
fi

# ---- lockstep: dock-sim's files, byte for byte ----
if [ "$MODE" = lockstep ]; then
  cmp "$WORK/sim/trajectory.csv" "$OUT/trajectory.csv" || die "trajectory.csv differs from dock-sim's"
  # summary.json too, but for the count of commands the plant refused: the old process's answer to
  # the step in flight may be there already, and the new one's answer to it is then a duplicate
  # (refused: at most one per topic); the physics above is byte for byte
  strip() { sed 's/"rejected_commands":[[:space:]]*[0-9]*/"rejected_commands": N/' "$1"; }
  [ "$(strip "$WORK/sim/summary.json")" = "$(strip "$OUT/summary.json")" ] || die "summary.json differs from dock-sim's"
  nrej=$(sed -n 's/.*"rejected_commands":[[:space:]]*\([0-9]*\).*/\1/p' "$OUT/summary.json")
  [ "${nrej:-9}" -le 2 ] || die "the plant refused $nrej commands (at most one duplicate answer per command topic)"
  grep -h "lockstep: step [0-9]* waits\|joined a run under way\|published again\|resuming the recording" "$WORK"/*.log
  echo "ok: dock-$ROLE restarted (SIG$SIG) in lockstep; trajectory.csv byte-identical to dock-sim, summary.json too but for $nrej refused duplicate(s)"
  exit 0
fi

# ---- real time ----
case $ROLE in
  impedance)
    grep -h "SAFE: ActuatorCommand lost\|alive again" "$WORK/plant.log"
    python3 - "$OUT" "$kill_ms" "$restart_ms" "${DOCK_SANITIZED:-0}" <<'EOF' || die "the restart of the controller in real time is not as required"
import sys
out, kill_ms, restart_ms, sanitized = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4] == "1"
rows = open(out + "/trajectory.csv").read().splitlines()[1:]
cmd = [int(r.split(",")[15]) for r in rows]  # cmd_step (column 16)
rx, src = {}, {}
for l in open(out + "/truth_rx.csv").read().splitlines()[1:]:
    s, r, w = (int(v) for v in l.split(","))
    rx[s], src[s] = r / 1e6, w / 1e6
cs = {}
for l in open(out + "/commands.csv").read().splitlines()[1:]:
    f = l.split(",")
    cs.setdefault(int(f[0]), (int(f[3]) / 1e6, int(f[4]) / 1e6))  # arrival (monotonic), source stamp
assert rows and rx and cs, "empty recorder files"
# the old controller's commands: written before the kill, by their source stamps brought onto the
# recorder's clock (the smallest arrival-minus-source offset), not by arrival: a loaded recorder
# took commands written before the kill 50 ms and more after it
offset = min(t - w for t, w in cs.values())
old = [s for s, (_, w) in cs.items() if w + offset <= kill_ms]
assert old, "no command of the old controller on record"
k_old = max(old)
# the new controller's commands: any step past the old one's last (the old is dead), told by the
# rows that applied them, not by the recorder's command log, which may lack some (KEEP_LAST: a
# sanitized recorder missed the new controller's first 75) nor by arrival times (bursts)
# the first zero-force row after the old controller's last command; the time between the source
# stamps (when the controller wrote it, when the plant wrote the row): a loaded recorder takes
# rows in bursts, so arrivals are not when the plant decided
z = next(k for k in range(k_old, len(cmd)) if cmd[k] == -1)
safe_ms = src[z] - cs[k_old][1]
late = [k for k in range(z, len(cmd)) if 0 <= cmd[k] <= k_old]
stale = [k for k in range(len(cmd)) if cmd[k] >= 0 and k - cmd[k] > 5]
applied_after = [k for k in range(z, len(cmd)) if cmd[k] > k_old]
assert applied_after, "no command of the new controller was ever applied"
f0 = applied_after[0]
k_new = cmd[f0]
fresh = [k for k in range(f0, len(cmd)) if cmd[k] >= k_new]
resume_ms = rx[f0] - restart_ms
print(f"old controller's last command step {k_old}; zero force from row {z}, {safe_ms:.1f} ms after it was written; "
      f"{f0 - z} rows at zero force; the new controller's first command step {k_new}, first applied at row {f0} "
      f"(recorded {resume_ms:.0f} ms after the restart); rows applying a fresh command from then on: {len(fresh)} of {len(cmd) - f0}")
hi = 50 if sanitized else 12
assert 0 <= safe_ms <= hi, f"zero force {safe_ms:.1f} ms after the last command (bound {hi} ms)"
assert not late, f"a command of the killed controller applied after the safe state: rows {late[:5]}"
assert not stale, f"a command older than 5 periods applied: rows {stale[:5]}"
assert all(cmd[k] == -1 for k in range(z, f0)), "a non-zero force between the kill and the new controller"
# obeyed again 108 ms after the restart measured (docs/fault-tolerance.md): a new process, its
# discovery and its proof by the start gate; 1 s bound (3 s sanitized), 10x the figure
resume_max = 3000 if sanitized else 1000
assert resume_ms < resume_max, f"the new controller was obeyed {resume_ms:.0f} ms after its restart (bound {resume_max} ms)"
assert len(fresh) >= 0.9 * (len(cmd) - f0), "the new controller's commands are not applied as a rule"
EOF
    # GNC aborted on the lost controller before contact: from the recorded rows and bus samples
    # (thrust away from the Target, closing speed falling), not from its log line
    /usr/bin/python3 "$SRC/tests/deploy/check_backs_away.py" "$OUT" || die "GNC did not back away after the controller was lost"
    ;;
  gnc)
    h1=$(sed -nE 's/.*scenario ([0-9a-f]{16}) published.*/\1/p' "$WORK/gnc.log")
    h2=$(sed -nE 's/.*scenario ([0-9a-f]{16}) published.*/\1/p' "$WORK/gnc2.log")
    echo "scenario hash: killed dock-gnc $h1, restarted $h2"
    [ -n "$h1" ] && [ "$h1" = "$h2" ] || die "the restarted dock-gnc published another scenario hash"
    grep -h "SAFE: ThrustCommand lost\|ThrustCommand from dock-gnc alive again\|published again" "$WORK"/plant.log
    grep -q "ThrustCommand from dock-gnc alive again.*fresh commands" "$WORK/plant.log" || die "the plant did not obey the new GNC"
    grep -q "published again (a restarted dock-gnc)" "$WORK/plant.log" || die "the plant did not see the republished scenario"
    # zero thrust while it is gone, from the recorded rows: every row the plant wrote after the
    # killed GNC's last command had aged past the bound (5 periods; 12 ms after the kill) and before
    # the new GNC was even started applies F_thr = 0; thrust applied before the kill and after the
    # restart (the premise: a guided approach that thrusts)
    python3 - "$OUT" "$kill_ms" "$restart_ms" <<'EOF' || die "thrust was applied while dock-gnc was gone"
import sys
out, kill_ms, restart_ms = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
rows = open(out + "/trajectory.csv").read().splitlines()
col = rows[0].split(",").index("F_thr")
f_thr = [float(r.split(",")[col]) for r in rows[1:]]
rx, src = {}, {}
for l in open(out + "/truth_rx.csv").read().splitlines()[1:]:
    s, r, w = (int(v) for v in l.split(","))
    rx[s], src[s] = r / 1e6, w / 1e6
offset = min(rx[s] - src[s] for s in rx)  # source stamps onto the recorder's monotonic clock
when = {s: src[s] + offset for s in src}
gone = [k for k in range(len(f_thr)) if k in when and kill_ms + 12 <= when[k] <= restart_ms]
before = [k for k in range(len(f_thr)) if k in when and when[k] < kill_ms and f_thr[k] != 0]
after = [k for k in range(len(f_thr)) if k in when and when[k] > restart_ms and f_thr[k] != 0]
print(f"rows while dock-gnc was gone: {len(gone)}, thrust in {sum(1 for k in gone if f_thr[k] != 0)}; "
      f"rows thrusting before the kill {len(before)}, after the restart {len(after)}")
assert len(gone) >= 100, "fewer than 100 rows between the kill and the restart: no outage judged"
assert before and after, "no thrust before the kill or after the restart: nothing to judge"
bad = [k for k in gone if f_thr[k] != 0]
assert not bad, f"thrust applied while dock-gnc was gone: rows {bad[:5]}, F_thr {[f_thr[k] for k in bad[:5]]}"
EOF
    ;;
esac
v=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$OUT/summary.json")
echo "ok: dock-$ROLE restarted (SIG$SIG) in real time; run complete, verdict $v (reported, not asserted)"
