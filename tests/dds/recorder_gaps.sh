#!/bin/sh
# Recorder gaps (issue 10), the default case F through dock-launch in lockstep (the main job,
# ./scripts/demo.sh, with --no-plot and its own domain):
#   main      no fault: exit 0, trajectory.csv and summary.json byte-identical to dock-sim, and
#             recording.json reports no gap (0 missing, no range, both topics) nor does the recorder's
#             end line ("with gaps")
#   gap PAUSE the recorder is stopped (SIGSTOP) for PAUSE seconds mid-run: LatchStatus (reliable,
#             KEEP_LAST 64: the monitor's writer and the recorder's reader overwrite what a stopped
#             reader has not taken) loses samples while PlantTruth (KEEP_ALL: the plant waits) loses
#             none. recording.json must say so: LatchStatus missing > 0, its ranges after the rows
#             recorded before the stop, received + missing = the steps it spans, and the end line
#             "with gaps"; the trajectory and summary are still dock-sim's (nothing else lost).
#             PAUSE 0 (no stop) must fail this check: that is how the test shows it can fail.
# Usage: recorder_gaps.sh MODE BIN_DIR WORK DOMAIN [PAUSE]
set -u
mode=$1 bin=$2 work=$3 domain=$4 pause=${5:-1.5}
here=$(dirname "$0")
rm -rf "$work" && mkdir -p "$work" || exit 1
out=$work/out
fail() {
  echo "FAIL: $*"; echo "---- dock-launch stderr (last 20 lines)"; tail -n 20 "$work/err" 2>/dev/null
  [ -n "${rec:-}" ] && kill -CONT "$rec" 2>/dev/null
  [ -n "${launcher:-}" ] && kill -TERM "$launcher" 2>/dev/null && wait "$launcher"
  exit 1
}
"$bin/dock-sim" --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim failed"
"$bin/dock-launch" --domain "$domain" --no-plot --out "$out" >"$work/stdout" 2>"$work/err" &
launcher=$!
before=-1
if [ "$mode" = gap ]; then
  i=0
  while [ $i -lt 600 ]; do # the recorder's pid, then 300 rows recorded (of 4560)
    rec=$(sed -n 's/^dock-recorder \([0-9]*\)$/\1/p' "$out/launch.pids" 2>/dev/null)
    [ -n "$rec" ] && [ "$(cat "$out/trajectory.csv.tmp" 2>/dev/null | wc -l)" -gt 300 ] && break
    kill -0 "$launcher" 2>/dev/null || fail "dock-launch ended before the recorder recorded 300 rows"
    sleep 0.05; i=$((i + 1))
  done
  [ $i -lt 600 ] || fail "the recorder never recorded 300 rows"
  if [ "$pause" != 0 ]; then
    kill -STOP "$rec" || fail "cannot stop the recorder"
    before=$(($(wc -l <"$out/trajectory.csv.tmp") - 1)) # rows on disk when it stopped (flushed as they come)
    sleep "$pause"
    kill -CONT "$rec"
    echo "dock-recorder stopped for $pause s after $before rows"
  fi
fi
i=0
while kill -0 "$launcher" 2>/dev/null && [ $i -lt 900 ]; do sleep 0.1; i=$((i + 1)); done
kill -0 "$launcher" 2>/dev/null && fail "dock-launch still running after 90 s"
wait "$launcher"
rc=$?
launcher="" rec=""
[ $rc -eq 0 ] || fail "dock-launch exited $rc"
cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from dock-sim's"
cmp "$work/sim/summary.json" "$out/summary.json" || fail "summary.json differs from dock-sim's"
end=$(grep '^dock-recorder: wrote ' "$work/err")
[ -n "$end" ] || fail "no end line from the recorder"
echo "$end"
python3 "$here/check_gaps.py" "$mode" "$out/recording.json" "$end" "$before" || fail "recording.json does not report what happened"
echo "ok: $mode: exit 0, trajectory and summary dock-sim's, gaps reported as they were"
