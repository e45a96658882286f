#!/bin/sh
# A participant that may publish ComponentHealth floods claims naming dock-impedance (16 every
# millisecond) from before the start until the plant runs: a health reader that kept 8 samples
# per component lost the real dock-impedance's RUNNING before the plant's start gate read it, and
# the run never started. Now each writer's newest sample is kept apart (dock_health_ledger.h):
# the run starts, and is dock-sim's byte for byte (judged from the recorded files).
# Usage: spoofed_health_before_start.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; grep -v 'deadline' "$work/dds.err" | tail -n 30; cat "$work/spoof.err"; exit 1; }
"$bin/dock-sim" --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim"
DOCK_SPOOF_BEFORE_START=1 timeout 60 "$tbin/dock-health-spoofer" --domain "$domain" --startup-timeout 25 2>"$work/spoof.err" &
spoof=$!
# the flood first: it is there before any component
sleep 1
"$bin/dock-launch" --domain "$domain" --no-plot --startup-timeout 20 --out "$work/dds" >/dev/null 2>"$work/dds.err"
rc=$?
wait "$spoof"; src=$?
sent=$(sed -n 's/^dock-health-spoofer: \([0-9]*\) claims naming dock-impedance sent before the plant .*/\1/p' "$work/spoof.err")
# its premise: it flooded from before the plant's start until the plant ran, more than 8 per 20 ms,
# and sent 64 right after the real RUNNING (seen by its own reader)
[ -n "$sent" ] && [ "$sent" -gt 1000 ] || fail "the spoofer sent ${sent:-no} claims: no flood to survive"
grep -q "64 right after the real RUNNING: yes" "$work/spoof.err" || fail "the spoofer never saw the real RUNNING (its premise)"
[ $rc -eq 0 ] || fail "dock-launch exited $rc: the claims denied the start ($sent claims)"
[ $src -eq 0 ] || fail "the spoofer never saw the plant run"
grep -q "dock-plant: ignored ComponentHealth naming dock-impedance (a state) from dock-health-spoofer" "$work/dds.err" ||
  fail "the plant did not report the spoofed claims"
cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || fail "trajectory differs from dock-sim"
echo "ok: $sent claims naming dock-impedance before and during the start: the run started, trajectory byte-identical to dock-sim"
