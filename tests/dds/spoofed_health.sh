#!/bin/sh
# A participant that may publish ComponentHealth claims "dock-impedance FAILED" during a lockstep
# run (issue 16, item 4): the plant ignores it and reports it, and the run is dock-sim's byte for
# byte (judged from the recorded files, outside the plant).
# Usage: spoofed_health.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; tail -n 30 "$work/dds.err"; cat "$work/spoof.err"; exit 1; }
# T and settle long enough that the run is still going when the claims arrive
scn="--set U=0.7 --set settle_time=8"
# shellcheck disable=SC2086
"$bin/dock-sim" $scn --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim"
timeout 60 "$tbin/dock-health-spoofer" --domain "$domain" --startup-timeout 30 2>"$work/spoof.err" &
spoof=$!
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$domain" --no-plot $scn --out "$work/dds" >/dev/null 2>"$work/dds.err"
rc=$?
wait "$spoof"; src=$?
[ $src -eq 0 ] || fail "the spoofer did not get to send its claims (exit $src)"
[ $rc -eq 0 ] || fail "dock-launch exited $rc: the claim stopped the run"
grep -q "dock-plant: ignored ComponentHealth naming dock-impedance (FAILED) from dock-health-spoofer" "$work/dds.err" ||
  fail "the plant did not report the spoofed sample"
cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || fail "trajectory differs from dock-sim"
echo "ok: the spoofed FAILED was ignored and reported; trajectory byte-identical to dock-sim"
