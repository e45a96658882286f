#!/bin/sh
# Recorder gaps (issue 10), the default case F through dock-launch in lockstep (the main job,
# ./scripts/demo.sh, with --no-plot and its own domain):
#   none      no fault: exit 0, trajectory.csv and summary.json byte-identical to dock-sim, and
#             recording.json reports no gap (0 missing, no range, both topics) nor does the recorder's
#             end line ("with gaps"); every stepwise topic's recorded steps are 0..last
#   gap       the recorder is stopped (SIGSTOP) mid-run until its loss of LatchStatus is certain,
#             judged from outside it (below); recording.json must say so: LatchStatus missing > 0,
#             every topic's reported ranges exactly the steps recording.h5 lacks, the step known
#             lost among them, the end line "with gaps"; the trajectory and summary are still
#             dock-sim's (PlantTruth, KEEP_ALL, loses nothing).
#   gap nostop  the same check without the stop must fail: that is how the test shows it can fail.
# The loss made certain (LatchStatus is RELIABLE KEEP_LAST 64: the monitor's writer keeps the
# newest 64 statuses for a reader that has not acknowledged them; what reached the stopped
# recorder's socket is still delivered after SIGCONT):
#   1. the plant is never throttled before the loss is certain: Cyclone 0.10.2 blocks a reliable
#      writer once its unacknowledged bytes pass a watermark that starts at 30 kB and grows only
#      while the writer is throttled, so how far the run went on while the recorder was stopped
#      depended on the run before the stop (a 1.5 s stop lost nothing in 4 runs of 12). Fixed here
#      (CYCLONEDDS_URI, before the launcher's loopback file) at 4 MB: more than the rest of the run's
#      PlantTruth and LatchSensor samples
#   2. the stopped recorder's UDP sockets drop datagrams (the kernel's counter, ss -uamp): its data
#      socket is full and, stopped, never drains, so every later datagram is refused
#   3. a side observer (dock-echo, a reader of the monitor's LatchStatus writer) sees the monitor
#      write more than 64 + MARGIN statuses past the step it saw when the drops began: the writer
#      history has replaced them, so the statuses from that step + MARGIN back to the drops' start
#      (MARGIN bounds how far the observer may lag the writer) can reach the recorder by no path
#   then SIGCONT. A premise not met within 60 s fails the test; it never skips.
# Usage: recorder_gaps.sh MODE BIN_DIR WORK DOMAIN [nostop]
set -u
mode=$1 bin=$2 work=$3 domain=$4 stop=${5:-stop}
here=$(dirname "$0")
margin=64 depth=64 # [steps] the observer's lag allowed; LatchStatus's history depth (docs/dds-topics.md)
rm -rf "$work" && mkdir -p "$work" || exit 1
out=$work/out
fail() {
  echo "FAIL: $*"; echo "---- dock-launch stderr (last 20 lines)"; tail -n 20 "$work/err" 2>/dev/null
  [ -n "${rec:-}" ] && kill -CONT "$rec" 2>/dev/null
  [ -n "${launcher:-}" ] && kill -TERM "$launcher" 2>/dev/null && wait "$launcher"
  [ -n "${echo_pid:-}" ] && kill -TERM "$echo_pid" 2>/dev/null
  exit 1
}
# [steps] the newest LatchStatus step the observer printed (-1: none yet)
observed() {
  tail -n 2 "$work/echo.jsonl" | sed -n 's/.*"sample":{"docking_id":[0-9]*,"step":\([0-9]*\),.*/\1/p' | tail -n 1 | grep . || echo -1
}
# [-] datagrams the kernel dropped on the recorder's UDP sockets
drops() {
  ss -uamnp | grep -A1 "pid=$rec," | sed -n 's/.*skmem:(.*,d\([0-9]*\))/\1/p' | awk '{ n += $1 } END { print n + 0 }'
}
"$bin/dock-sim" --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim failed"
if [ "$mode" = gap ]; then
  # the observer: the built-in loopback config (CYCLONEDDS_URI empty), read-only, printing as it takes
  CYCLONEDDS_URI='' "$bin/dock-echo" --domain "$domain" --duration 100 LatchStatus >"$work/echo.jsonl" 2>"$work/echo.err" &
  echo_pid=$!
  i=0
  until grep -q "read-only" "$work/echo.err" 2>/dev/null; do
    i=$((i + 1)); [ $i -lt 200 ] || fail "dock-echo did not start"; sleep 0.05
  done
  # the fragment, then the loopback file (a user's CYCLONEDDS_URI alone is used alone by dock-launch)
  loopback="$bin/../share/cyclonedds-loopback.xml"
  [ -r "$loopback" ] || fail "no $loopback"
  CYCLONEDDS_URI="<Internal><Watermarks><WhcHighInit>4MB</WhcHighInit><WhcHigh>4MB</WhcHigh></Watermarks></Internal>" \
    "$bin/dock-launch" --domain "$domain" --no-plot --dds-config "$loopback" --out "$out" >"$work/stdout" 2>"$work/err" &
else
  "$bin/dock-launch" --domain "$domain" --no-plot --out "$out" >"$work/stdout" 2>"$work/err" &
fi
launcher=$!
before=-1 lost=-1
if [ "$mode" = gap ]; then
  i=0
  while [ $i -lt 600 ]; do # the recorder's pid, then 300 rows recorded (of 4560)
    rec=$(sed -n 's/^dock-recorder \([0-9]*\)$/\1/p' "$out/launch.pids" 2>/dev/null)
    [ -n "$rec" ] && [ "$(cat "$out/trajectory.csv.tmp" 2>/dev/null | wc -l)" -gt 300 ] && break
    kill -0 "$launcher" 2>/dev/null || fail "dock-launch ended before the recorder recorded 300 rows"
    sleep 0.05; i=$((i + 1))
  done
  [ $i -lt 600 ] || fail "the recorder never recorded 300 rows"
  if [ "$stop" = stop ]; then
    [ "$(drops)" -eq 0 ] || fail "the recorder's sockets dropped datagrams before the stop"
    kill -STOP "$rec" || fail "cannot stop the recorder"
    before=$(($(wc -l <"$out/trajectory.csv.tmp") - 1)) # rows on disk when it stopped (flushed as they come)
    i=0 s1=-1 s2=-1
    while [ $i -lt 3000 ]; do # 20 ms polls, 60 s at most
      if [ $s1 -lt 0 ] && [ "$(drops)" -gt 0 ]; then s1=$(observed); fi
      if [ $s1 -ge 0 ]; then s2=$(observed); [ "$s2" -gt $((s1 + depth + margin)) ] && break; fi
      kill -0 "$launcher" 2>/dev/null || fail "dock-launch ended while the recorder was stopped"
      sleep 0.02; i=$((i + 1))
    done
    [ $i -lt 3000 ] || fail "no certain loss within 60 s: drops seen at observed step $s1, the monitor then at $s2"
    kill -CONT "$rec"
    lost=$((s1 + margin))
    echo "dock-recorder stopped after $before rows; its sockets dropped from observed step $s1; continued at step $s2: step $lost lost for certain"
  fi
fi
i=0
while kill -0 "$launcher" 2>/dev/null && [ $i -lt 900 ]; do sleep 0.1; i=$((i + 1)); done
kill -0 "$launcher" 2>/dev/null && fail "dock-launch still running after 90 s"
wait "$launcher"
rc=$?
launcher="" rec=""
[ -n "${echo_pid:-}" ] && kill -TERM "$echo_pid" 2>/dev/null && wait "$echo_pid"
echo_pid=""
[ $rc -eq 0 ] || fail "dock-launch exited $rc"
cmp "$work/sim/trajectory.csv" "$out/trajectory.csv" || fail "trajectory.csv differs from dock-sim's"
cmp "$work/sim/summary.json" "$out/summary.json" || fail "summary.json differs from dock-sim's"
end=$(grep '^dock-recorder: wrote ' "$work/err")
[ -n "$end" ] || fail "no end line from the recorder"
echo "$end"
/usr/bin/python3 "$here/check_gaps.py" "$mode" "$out" "$end" "$before" "$lost" || fail "recording.json does not report what happened"
echo "ok: $mode: exit 0, trajectory and summary dock-sim's, gaps reported as they were"
