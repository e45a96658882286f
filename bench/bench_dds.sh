#!/bin/sh
# The distributed stack's speed, measured side by side in one run (the machine is shared):
#  1. Cyclone's own ddsperf ping/pong round trip on loopback: the floor of a request/response loop;
#  2. dock-launch --time lockstep on case F: control steps per second, and its ratio to
#     1 / (ddsperf median round trip) (target >= 50 %);
#  3. dock-launch --time realtime at 1 kHz over 20 s: command age p50/p99/max and deadline misses
#     (target p99 < 200 us, no miss, on an idle machine).
# Every DDS process uses deploy/cyclonedds-loopback.xml; every step is bounded by timeout.
set -eu
cd "$(dirname "$0")/.."
[ -x build/bin/dock-launch ] || { cmake -S . -B build >/dev/null && cmake --build build -j2 >/dev/null; }
domain=${DOCK_BENCH_DOMAIN:-78}
cfg="file://$PWD/deploy/cyclonedds-loopback.xml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "== machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load $(cut -d' ' -f1-3 /proc/loadavg)"

echo "== 1. ddsperf ping/pong on loopback (domain $domain, 6 s)"
CYCLONEDDS_URI=$cfg timeout 15 ddsperf -i "$domain" -D 7 pong waitset >/dev/null 2>&1 &
pong=$!
sleep 0.5
CYCLONEDDS_URI=$cfg timeout 15 ddsperf -i "$domain" -D 6 ping waitset > "$work/ping.txt" 2>&1 || true
wait "$pong" 2>/dev/null || true
# ddsperf prints half the round trip; take the median of its per-second medians (skip the first second)
half_us=$(grep ' 50% ' "$work/ping.txt" | tail -n +2 | sed 's/.* 50% \([0-9.]*\)us.*/\1/' | sort -n |
          awk '{v[NR]=$1} END {if (NR == 0) exit 1; print v[int((NR + 1) / 2)]}') || {
  echo "ddsperf printed no latency: see $work/ping.txt"; cat "$work/ping.txt"; exit 3; }
rtt_us=$(awk -v h="$half_us" 'BEGIN {printf "%.1f", 2 * h}')
rtt_rate=$(awk -v r="$rtt_us" 'BEGIN {printf "%.0f", 1e6 / r}')
echo "ddsperf median round trip : $rtt_us us (printed half round trip $half_us us) -> $rtt_rate round trips/s"

echo "== 2. dock-launch --time lockstep, case F U = 0.7: T = 20 s and T = 2 s (start-up cancels out)"
run_lockstep() { # T -> wall seconds
  s=$(date +%s.%N)
  timeout 300 build/bin/dock-launch --domain "$domain" --time lockstep --set U=0.7 --set T="$1" \
    --set settle_time="$1" --no-plot --out "$work/ls$1" > "$work/ls$1.log" 2>&1 || {
    echo "dock-launch failed:"; tail -5 "$work/ls$1.log"; exit 3; }
  e=$(date +%s.%N)
  awk -v s="$s" -v e="$e" 'BEGIN {printf "%.3f", e - s}'
}
w20=$(run_lockstep 20)
w2=$(run_lockstep 2)
steps_per_s=$(awk -v a="$w20" -v b="$w2" 'BEGIN {printf "%.0f", 18000 / (a - b)}')
ratio=$(awk -v s="$steps_per_s" -v r="$rtt_rate" 'BEGIN {printf "%.0f", 100 * s / r}')
echo "wall time T=20: $w20 s, T=2: $w2 s -> lockstep $steps_per_s control steps/s"
echo "lockstep rate / ddsperf round-trip rate: $ratio % (target >= 50 %)"
verdict=$(grep -o '"verdict":[^,]*' "$work/ls20/summary.json" | head -1)
echo "verdict: $verdict"

echo "== 3. dock-launch --time realtime at 1 kHz over 20 s"
timeout 120 build/bin/dock-launch --domain "$domain" --time realtime --set U=0.7 --set T=20 --set settle_time=20 \
  --no-plot --out "$work/rt" > "$work/rt.log" 2>&1 || { echo "dock-launch realtime failed:"; tail -5 "$work/rt.log"; exit 3; }
grep 'dock-plant: realtime:' "$work/rt.log" | sed 's/^dock-plant: //'
echo "(targets: p99 command age < 200 us and no deadline miss, on an idle machine)"
