#!/bin/sh
# A run killed outright (SIGKILL: no trap) leaves its namespaces; the next run of the same tag
# removes them, and only them: a stale tag's namespaces whose owner pid is gone are deleted, a
# live owner's are kept, and another tag's are not looked at.
# Usage: netns_reap.sh SRC
set -u
NS="$1/deploy/avionics/netns-hosts.sh"
. "$1/tests/skip.sh"
[ "$(id -u)" -eq 0 ] || dock_skip "network namespaces need root"
err=$(mktemp) || exit 1
sh -c 'exit 0' & dead=$!
wait "$dead"
kill -0 "$dead" 2>/dev/null && dock_skip "pid $dead was reused at once"
sleep 600 & live=$!
stale="dkrp$dead" kept="dkrp$live" other="dkrq$dead" mine="dkrp$$"
trap 'rm -f "$err"; kill "$live" 2>/dev/null; for p in $stale $kept $other $mine; do sh "$NS" down "$p"; done' EXIT
for n in "$stale-sw" "$stale-gnc" "$kept-sw" "$other-sw"; do ip netns add "$n" || { echo "FAIL: ip netns add $n"; exit 1; }; done
sh "$NS" up "$mine" 2>"$err" || { echo "FAIL: up $mine"; cat "$err"; exit 1; }
list=$(ip netns list | cut -d' ' -f1)
ok=1
for n in "$stale-sw" "$stale-gnc"; do
  echo "$list" | grep -qx "$n" && { echo "FAIL: stale $n (owner $dead gone) is still there"; ok=0; }
done
for n in "$kept-sw" "$other-sw" "$mine-sw" "$mine-sim"; do
  echo "$list" | grep -qx "$n" || { echo "FAIL: $n was removed"; ok=0; }
done
grep -q "removing the namespaces of $stale" "$err" || { echo "FAIL: the removal was not said"; cat "$err"; ok=0; }
[ $ok = 1 ] && echo "ok: $stale reaped; $kept (live owner), $other (another tag) and $mine kept"
[ $ok = 1 ]
