#!/bin/sh
# The namespace hosts are torn down on every exit path: a run that fails (programs missing)
# and a run stopped by SIGTERM in the middle both leave no namespace and no process behind.
# Usage: netns_teardown.sh SRC BIN WORK DOMAIN
set -u
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4
NS="$SRC/deploy/avionics/netns-hosts.sh"
P1="dktf$$" P2="dktk$$"
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
trap 'sh "$NS" down "$P1"; sh "$NS" down "$P2"' EXIT
ok=1
sh "$NS" run --bin /nonexistent --prefix "$P1" --domain "$DOMAIN" --out "$WORK/fail" --timeout 20 >"$WORK/fail.txt" 2>&1
rc=$?
echo "run with missing programs exited $rc"
[ $rc -eq 1 ] || { echo "FAIL: it exited $rc, expected 1 (a failed run)"; ok=0; }
[ -z "$(ip netns list | grep "^$P1-")" ] || { echo "FAIL: namespaces left after a failed run"; ok=0; }
# a real-time run of 20 s, stopped 1 s after it started
sh "$NS" run --bin "$BIN" --prefix "$P2" --domain "$DOMAIN" --out "$WORK/kill" --time realtime --timeout 60 \
  -- --set U=0.05 >"$WORK/kill.txt" 2>&1 &
pid=$!
i=0
while ! grep -q "dock-plant: RUNNING" "$WORK/kill/plant.log" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
grep -q "dock-plant: RUNNING" "$WORK/kill/plant.log" 2>/dev/null || { echo "FAIL: the stack never ran"; cat "$WORK/kill.txt"; ok=0; }
ip netns list | grep -c "^$P2-" | sed 's/^/namespaces while running: /'
kill -TERM $pid
wait $pid
echo "run stopped by SIGTERM exited $?"
[ -z "$(ip netns list | grep "^$P2-")" ] || { echo "FAIL: namespaces left after SIGTERM"; ok=0; }
left=$(pgrep -f -- "--domain $DOMAIN " | wc -l)
[ "$left" -eq 0 ] || { echo "FAIL: $left processes of domain $DOMAIN left"; ok=0; }
[ $ok -eq 1 ] || exit 1
echo "ok: no namespace and no process left after a failure and after SIGTERM"
