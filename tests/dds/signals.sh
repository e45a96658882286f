#!/bin/sh
# Signals in the middle of a run (issue 10), judged from outside the processes:
#   launch SIG TIME  SIGINT or SIGTERM to dock-launch itself: it exits 3 (common/dock_exit.h) within
#                    10 s, no process of the run is left (the pids of OUT/launch.pids, and pgrep for
#                    the run's domain), OUT/launch.pids is gone, and the run files are whole and
#                    marked: recording.json and summary.json say "run_end": "stopped_by_signal",
#                    "verdict_final": false; no *.tmp; every row whole (lockstep: dock-sim's first rows)
#   plant SIG TIME   SIGTERM to dock-plant mid-step: it logs "stopped by signal 15 at step N" and
#                    exits 3 (dock-launch names that status), dock-launch stops the others and
#                    exits 1; the same checks of processes and files, and the recorder's detail says
#                    that dock-plant had left
# TIME: lockstep or realtime. Case F at T = 30 s, so the run is still going when the signal comes.
# Usage: signals.sh WHAT SIG TIME BIN_DIR WORK DOMAIN
set -u
what=$1 sig=$2 time=$3 bin=$4 work=$5 domain=$6
rm -rf "$work" && mkdir -p "$work" || exit 1
out=$work/out
fail() {
  echo "FAIL: $*"; echo "---- dock-launch stderr (last 30 lines)"; tail -n 30 "$work/err" 2>/dev/null
  [ -n "${launcher:-}" ] && kill -KILL "$launcher" 2>/dev/null
  [ -f "$work/pids" ] && while read -r _n _p; do kill -KILL "$_p" 2>/dev/null; done <"$work/pids"
  exit 1
}
scen="--set T=30"
if [ "$time" = lockstep ]; then
  # shellcheck disable=SC2086
  "$bin/dock-sim" $scen --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim failed"
fi
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$domain" --no-plot --time "$time" $scen --out "$out" >"$work/stdout" 2>"$work/err" &
launcher=$!
i=0
while [ $i -lt 300 ]; do # up to 30 s for the run to start
  grep -q "dock-plant: RUNNING" "$work/err" 2>/dev/null && [ -f "$out/launch.pids" ] &&
    [ "$(wc -l <"$out/launch.pids")" -eq 5 ] && break
  kill -0 "$launcher" 2>/dev/null || fail "dock-launch ended before the run started"
  sleep 0.1; i=$((i + 1))
done
[ $i -lt 300 ] || fail "the run never started"
cp "$out/launch.pids" "$work/pids"
# mid-run: once 500 rows of 30000 are recorded (lockstep may take a moment to start on a loaded machine)
i=0
while [ $i -lt 300 ] && [ "$(cat "$out/trajectory.csv.tmp" 2>/dev/null | wc -l)" -lt 500 ]; do sleep 0.1; i=$((i + 1)); done
[ $i -lt 300 ] || fail "fewer than 500 rows recorded after 30 s"
case $what in
  launch) target=$launcher; expect_rc=3 ;;
  plant) target=$(sed -n 's/^dock-plant \([0-9]*\)$/\1/p' "$work/pids"); expect_rc=1 ;;
  *) echo "unknown $what"; exit 2 ;;
esac
[ -n "$target" ] || fail "no pid to signal"
t0=$(date +%s%N)
kill -"$sig" "$target" || fail "cannot signal $target"
if [ "$what" = plant ]; then # the plant's own exit, seen from here (dock-launch reaps it within 10 ms)
  i=0
  while kill -0 "$target" 2>/dev/null && [ $i -lt 500 ]; do sleep 0.01; i=$((i + 1)); done
  pms=$((($(date +%s%N) - t0) / 1000000))
  echo "dock-plant gone $pms ms after SIGTERM"
  [ $pms -lt 1000 ] || fail "dock-plant took $pms ms to end (bound 1000 ms)"
fi
i=0
while kill -0 "$launcher" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
kill -0 "$launcher" 2>/dev/null && fail "dock-launch still running 10 s after the signal"
wait "$launcher"
rc=$?
launcher=""
ms=$((($(date +%s%N) - t0) / 1000000))
echo "SIG$sig to $what ($time): dock-launch exited $rc, $ms ms after the signal"
[ $rc -eq $expect_rc ] || fail "dock-launch exited $rc, expected $expect_rc"
case $sig in INT) signum=2 ;; TERM) signum=15 ;; *) signum=$sig ;; esac
if [ "$what" = launch ]; then
  grep -q "^dock-launch: stopped by signal $signum; stopping the processes" "$work/err" || fail "dock-launch did not say it was stopped by signal $signum"
else
  grep -Eq "^dock-plant: stopped by signal $signum at step [0-9]+" "$work/err" || fail "dock-plant did not say it was stopped by signal $signum"
  grep -q "^dock-launch: dock-plant exited with status 3; stopping the others" "$work/err" || fail "dock-launch did not name dock-plant's exit status 3"
fi
# no process of the run is left
left=0
while read -r n p; do
  if kill -0 "$p" 2>/dev/null; then echo "FAIL: $n (pid $p) is still running"; kill -KILL "$p"; left=1; fi
done <"$work/pids"
others=$(pgrep -f -- "bin/dock-[a-z-]+ .*--domain $domain( |\$)")
[ -z "$others" ] || { echo "FAIL: processes of domain $domain still running: $others"; kill -KILL $others; left=1; }
[ $left -eq 0 ] || fail "processes left"
[ ! -e "$out/launch.pids" ] || fail "launch.pids left behind"
leftover=$(ls "$out" | grep '\.tmp$')
[ -z "$leftover" ] || fail "temporary files left: $leftover"
for f in trajectory.csv summary.json recording.json; do [ -s "$out/$f" ] || fail "no $out/$f"; done
python3 - "$out" "$what" <<'PY' || fail "the files do not say that the run was interrupted"
import json, sys
out, what = sys.argv[1], sys.argv[2]
rec = json.load(open(out + "/recording.json"))
summ = json.load(open(out + "/summary.json"))
text = open(out + "/trajectory.csv").read()
assert text.endswith("\n"), "the trajectory does not end with a whole line"
rows = text.split("\n")[1:-1]
assert rows and all(r.count(",") == 17 for r in rows), "a row is not whole"
assert rec["run_end"] == "stopped_by_signal", "recording.json run_end %r" % rec["run_end"]
assert summ.get("run_end") == "stopped_by_signal" and summ.get("verdict_final") is False, "summary.json is not marked"
assert rec["verdict_final"] is False and rec["last_row_received"] is False
assert rec["rows"] == len(rows) > 100, "rows %d in recording.json, %d in the file" % (rec["rows"], len(rows))
assert rec["missing_samples"]["PlantTruth"]["missing"] == 0
if what == "plant":
    assert "dock-plant had left" in rec["detail"], "the detail does not say the plant had left: %r" % rec["detail"]
print("recording.json: %s (%s), %d rows; summary.json verdict %s, not final" % (rec["run_end"], rec["detail"], len(rows), summ["verdict"]))
PY
if [ "$what" = plant ]; then
  k=$(sed -nE 's/^dock-plant: stopped by signal [0-9]+ at step ([0-9]+).*/\1/p' "$work/err")
  n=$(($(wc -l <"$out/trajectory.csv") - 1))
  [ "$n" -le $((k + 1)) ] || fail "$n rows recorded, more than the plant's $((k + 1)) steps"
  echo "dock-plant stopped at step $k; $n rows recorded"
fi
if [ "$time" = lockstep ]; then
  n=$(wc -l <"$out/trajectory.csv")
  head -n "$n" "$work/sim/trajectory.csv" | cmp - "$out/trajectory.csv" || fail "the rows are not dock-sim's first rows"
  echo "the $((n - 1)) rows are dock-sim's first $((n - 1)), byte for byte"
fi
echo "ok: SIG$sig to $what ($time): exit $rc in $ms ms, no process left, files whole and marked stopped_by_signal"
