#!/bin/sh
# A participant that may publish ComponentHealth makes claims naming dock-impedance; judged from
# the recorded files, outside the plant.
#   during : "dock-impedance FAILED" once the plant runs, in a lockstep run: the plant ignores it
#            and reports it, and the run is dock-sim's byte for byte
#   before : 16 claims a millisecond from before the start until the plant runs, and 64 right after
#            the real RUNNING (DOCK_SPOOF_BEFORE_START): a health reader that kept 8 samples per
#            component lost the real RUNNING before the plant's start gate read it, and the run
#            never started. Each writer's newest sample is kept apart now (dock_health_ledger.h):
#            the run starts, and is dock-sim's byte for byte
# Usage: spoofed_health.sh during|before BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
mode=$1 bin=$2 tbin=$3 work=$4 domain=$5
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; grep -v 'deadline' "$work/dds.err" | tail -n 30; cat "$work/spoof.err"; exit 1; }
case $mode in
  # T and settle long enough that the run is still going when the claims arrive
  during) scn="--set U=0.7 --set settle_time=8" env="" what="FAILED" spoof_up=30 launch_up="" ;;
  before) scn="" env="DOCK_SPOOF_BEFORE_START=1" what="a state" spoof_up=25 launch_up="--startup-timeout 20" ;;
  *) echo "spoofed_health.sh: unknown mode $mode"; exit 2 ;;
esac
# shellcheck disable=SC2086
"$bin/dock-sim" $scn --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim"
# shellcheck disable=SC2086
env $env timeout 60 "$tbin/dock-health-spoofer" --domain "$domain" --startup-timeout $spoof_up 2>"$work/spoof.err" &
spoof=$!
[ $mode = before ] && sleep 1 # the flood first: it is there before any component
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$domain" --no-plot $launch_up $scn --out "$work/dds" >/dev/null 2>"$work/dds.err"
rc=$?
wait "$spoof"; src=$?
if [ $mode = before ]; then
  sent=$(sed -n 's/^dock-health-spoofer: \([0-9]*\) claims naming dock-impedance sent before the plant .*/\1/p' "$work/spoof.err")
  # its premise: it flooded from before the plant's start until the plant ran, more than 8 per
  # 20 ms, and sent 64 right after the real RUNNING (seen by its own reader)
  [ -n "$sent" ] && [ "$sent" -gt 1000 ] || fail "the spoofer sent ${sent:-no} claims: no flood to survive"
  grep -q "64 right after the real RUNNING: yes" "$work/spoof.err" || fail "the spoofer never saw the real RUNNING (its premise)"
  [ $rc -eq 0 ] || fail "dock-launch exited $rc: the claims denied the start ($sent claims)"
  [ $src -eq 0 ] || fail "the spoofer never saw the plant run"
else
  [ $src -eq 0 ] || fail "the spoofer did not get to send its claims (exit $src)"
  [ $rc -eq 0 ] || fail "dock-launch exited $rc: the claim stopped the run"
fi
grep -q "dock-plant: ignored ComponentHealth naming dock-impedance ($what) from dock-health-spoofer" "$work/dds.err" ||
  fail "the plant did not report the spoofed claims"
cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || fail "trajectory differs from dock-sim"
if [ $mode = before ]; then
  echo "ok: $sent claims naming dock-impedance before and during the start: the run started, trajectory byte-identical to dock-sim"
else
  echo "ok: the spoofed FAILED was ignored and reported; trajectory byte-identical to dock-sim"
fi
