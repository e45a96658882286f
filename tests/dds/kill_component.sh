#!/bin/sh
# Kill one component in the middle of a run: dock-launch must fail, name it, and leave no
# process behind.
# Usage: kill_component.sh BIN_DIR WORK DOMAIN NAME
set -u
bin=$1 work=$2 domain=$3 name=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
# real time, so the run lasts long enough (20 s of simulated time) to be interrupted
"$bin/dock-launch" --domain "$domain" --no-plot --time realtime --set U=0.05 --out "$work/out" 2>"$work/err" &
launcher=$!
pid=""
i=0
while [ $i -lt 200 ]; do   # up to 20 s for the processes to be running
  if grep -q "dock-plant: RUNNING" "$work/err" 2>/dev/null && [ -f "$work/out/launch.pids" ]; then
    cp "$work/out/launch.pids" "$work/pids"
    pid=$(sed -n "s/^$name \([0-9]*\)$/\1/p" "$work/pids")
    break
  fi
  sleep 0.1; i=$((i + 1))
done
if [ -z "$pid" ]; then echo "FAIL: $name never started"; kill "$launcher"; wait "$launcher"; cat "$work/err"; exit 1; fi
sleep 0.5
kill -9 "$pid"
wait "$launcher"
rc=$?
echo "dock-launch exited $rc"
ok=1
# exactly 1 (DOCK_EXIT_FAILURE, a component failed): not 0, nor a crash or a sanitizer's 86
[ $rc -eq 1 ] || { echo "FAIL: dock-launch exited $rc, expected 1"; ok=0; }
grep -E "^dock-launch: $name was killed by signal 9" "$work/err" || { echo "FAIL: the launcher did not name $name"; ok=0; }
while read -r n p; do
  if kill -0 "$p" 2>/dev/null; then echo "FAIL: $n (pid $p) is still running"; kill -9 "$p"; ok=0; fi
done <"$work/pids"
[ $ok -eq 1 ] || { cat "$work/err"; exit 1; }
echo "ok: $name named, every process gone"
