#!/bin/sh
# The distributed stack's speed and timeliness, measured side by side in one run (the machine is
# shared, so every figure is set against a baseline taken in the same run):
#  1. cyclictest -m -p 80 -i 1000 -D 20 -q -h: the machine's own wake-up latency floor at 1 kHz
#     (p50, p99, p99.9 from the 1-us histogram, max, wake-ups later than 500 us and of 1 ms or more);
#  2. ddsperf ping/pong on loopback: median round trip, round trips/s, and CPU time and context
#     switches per round trip (ping + pong, from /usr/bin/time; round trips counted from ddsperf's
#     per-second "cnt");
#  3. dock-launch --time lockstep, case F, multi-process and --composed (one process, components as
#     threads): steps/s, CPU and context switches per step over all processes of the run, from
#     T = 20 s minus T = 2 s (start-up and discovery cancel out); /usr/bin/time on dock-launch counts
#     its reaped children, which the script checks against the children's /proc/PID/stat.
#     Targets: steps/s >= 50 % of ddsperf's round trips/s, CPU per step <= 3x ddsperf's CPU per
#     round trip; --composed >= 20,000 steps/s;
#  4. dock-launch --time realtime at 1 kHz over 20 s of case F, without and with --rt-priority 80,
#     back to back, each with a cyclictest (as in 1) over the same 20 s: the plant's final realtime
#     line (sensor-to-command latency p50/p99/p99.9/max, deadline misses, period-start jitter).
#     Targets: misses <= that cyclictest's wake-ups later than half a period (500 us);
#     latency p99 <= that cyclictest's p99 + 2 x ddsperf's median round trip.
# A Markdown table of every figure with its baseline or target and met / not met ends the output.
# Per step and per round trip also: UDP datagrams (this bench's own network namespace benchwt-PID),
# context switches and CPU per role and thread kind (bench/thread_cpu.py), ddsperf in listener and
# waitset modes. Options: --quick (parts 2 3), --cgroup (5: CPU budget per role, bench_dds_more.sh),
# --load (6: beside stress-ng --cpu 2), --levers (7: Cyclone settings, no recorder), --all.
#
# Every DDS process uses deploy/cyclonedds-loopback.xml (DOCK_BENCH_CONFIG to change); every step
# is bounded by timeout; about 100 s in all. Environment: DOCK_BENCH_DOMAIN (78), DOCK_BENCH_PARTS
# ("1 2 3 4": the parts to run; a part left out is listed as "not run", never skipped silently),
# DOCK_BENCH_RT_CPUS (a --cpu LIST for the realtime runs, default none), DOCK_LAUNCH (the launcher,
# default build/bin/dock-launch).
# Exit status: 0 every target of the parts run met; 2 a target not met; 3 a tool or flag missing, a run failed, or a
# program did not print the line this script reads.
set -eu
cd "$(dirname "$0")/.."
root=$PWD

# Every DDS process of the bench runs in a network namespace of its own, benchwt-PID, which also
# makes its /proc/net/snmp count only the bench's datagrams. nsenter joins only the network
# namespace (ip netns exec would remount /sys and hide the cgroup mounts of part 5).
if [ -z "${DOCK_BENCH_NS:-}" ]; then
  ns=benchwt-$$
  command -v nsenter >/dev/null 2>&1 && command -v ip >/dev/null 2>&1 || { echo "bench_dds: needs ip and nsenter"; exit 3; }
  ip netns add "$ns" || { echo "bench_dds: cannot create the network namespace $ns (needs root)"; exit 3; }
  trap 'ip netns del "$ns" 2>/dev/null' EXIT
  trap 'exit 3' INT TERM
  ip -n "$ns" link set lo up
  rc=0
  nsenter --net="/var/run/netns/$ns" env DOCK_BENCH_NS="$ns" sh "$0" "$@" || rc=$?
  exit $rc
fi

die() { echo "bench_dds: $*"; exit 3; }
need() { command -v "$1" >/dev/null 2>&1 || die "$1 not found (apt-get install $2; see scripts/packages/bench.txt)"; }
need cyclictest rt-tests
need ddsperf cyclonedds-tools
[ -x /usr/bin/time ] || die "/usr/bin/time not found (apt-get install time; see scripts/packages/bench.txt)"
[ -x build/bin/dock-launch ] || { cmake -S . -B build >/dev/null && cmake --build build -j2 >/dev/null; } ||
  die "build failed"
launch=${DOCK_LAUNCH:-$root/build/bin/dock-launch}
domain=${DOCK_BENCH_DOMAIN:-78}
config=${DOCK_BENCH_CONFIG:-$root/deploy/cyclonedds-loopback.xml}
parts=${DOCK_BENCH_PARTS:-1 2 3 4}
for a in "$@"; do
  case $a in
    --quick) parts="2 3" ;;
    --cgroup) parts="$parts 5" ;;
    --load) parts="$parts 6" ;;
    --levers) parts="$parts 7" ;;
    --all) parts="1 2 3 4 5 6 7" ;;
    *) echo "bench_dds: unknown option $a (--quick, --cgroup, --load, --levers, --all)"; exit 3 ;;
  esac
done
rt_cpus=${DOCK_BENCH_RT_CPUS:-}
work=$(mktemp -d)
bg=""
cleanup() {
  for p in $bg; do kill -TERM "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 3' INT TERM
hz=$(getconf CLK_TCK)

# Results: one "key value" line each in $work/results; the final table reads them.
put() { echo "$1 $2" >> "$work/results"; }
get() { awk -v k="$1" '$1 == k {v = $2} END {if (v != "") print v; else exit 1}' "$work/results" 2>/dev/null; }
calc() { awk "BEGIN {printf \"$1\", $2}"; }
has_part() { case " $parts " in *" $1 "*) return 0 ;; esac; return 1; }
launch_has() { "$launch" --help 2>&1 | grep -q -- "$1"; }
time_fmt='%e %U %S %w %c'   # wall, user, system seconds, voluntary, involuntary context switches
last_line() { tail -n 1 "$1"; }  # /usr/bin/time -o: a "Command exited with ..." line may come first

echo "== machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== config $config, domain $domain, parts: $parts"

# ---- 1. cyclictest ------------------------------------------------------------------------------

# cyclictest_run FILE: 20 s at 1 kHz, SCHED_FIFO 80, memory locked, 1-us histogram up to 10 ms
cyclictest_run() {
  timeout 40 cyclictest -m -p 80 -i 1000 -D 20 -q -h 10000 > "$1" 2>&1 ||
    { tail -3 "$1"; die "cyclictest failed (it needs root for SCHED_FIFO and mlockall)"; }
}

# cyclictest_stats FILE PREFIX: PREFIX_p50 _p99 _p999 _max (us; a quantile in the overflow is given as
# 10000, the histogram's end), _late500 (wake-ups 500 us late or more: 1-us buckets, so "later than
# 500 us" to the histogram's resolution), _late1ms (1000 us or more, overflows included), _n (wake-ups)
cyclictest_stats() {
  awk -v pre="$2" '
    /^# Max Latencies:/ { max = $4 + 0 }
    /^# Histogram Overflows:/ { ovf = $4 + 0 }
    /^[0-9]+[ \t]+[0-9]+/ { b = $1 + 0; c[b] = $2 + 0; n += $2; if (b > top) top = b
                            if (b >= 500) l5 += $2; if (b >= 1000) l1 += $2 }
    END {
      n += ovf; if (n == 0) exit 1
      split("0.5 0.99 0.999", q, " "); split("p50 p99 p999", k, " ")
      for (i = 1; i <= 3; i++) {
        cum = 0; v = top + 1   # in the overflow: the end of the histogram, a lower bound
        for (b = 0; b <= top; b++) { cum += c[b]; if (cum >= q[i] * n) { v = b; break } }
        print pre "_" k[i], v
      }
      print pre "_max", max; print pre "_late500", l5 + ovf; print pre "_late1ms", l1 + ovf; print pre "_n", n
    }' "$1" >> "$work/results" || { tail -5 "$1"; die "cyclictest printed no histogram ($1)"; }
}

part_cyclictest() {
  echo "== 1. cyclictest -m -p 80 -i 1000 -D 20 -q -h 10000 (the machine alone, 20 s)"
  cyclictest_run "$work/ct.txt"
  cyclictest_stats "$work/ct.txt" ct
  echo "wake-up latency p50 $(get ct_p50) us, p99 $(get ct_p99) us, p99.9 $(get ct_p999) us, max $(get ct_max) us;" \
       "$(get ct_late500) of $(get ct_n) wake-ups later than 500 us, $(get ct_late1ms) of 1 ms or more"
}

# ---- 2. ddsperf ---------------------------------------------------------------------------------

udp_out() { awk '/^Udp:/ && ++n == 2 {print $5}' /proc/net/snmp; }   # OutDatagrams of this namespace
poller="/usr/bin/python3 $root/bench/thread_cpu.py"

# ddsperf_run MODE D [TAG]: ping for D s against a pong, in MODE (listener: the answer is written from
# Cyclone's receive thread; waitset: from ddsperf's own thread, a second wake-up per hop). Puts
# dp_MODETAG_D_{rts,udp} and the thread file $work/dp-MODETAG-D.threads; the median of the
# per-second medians (without the first report) in $work/dp-MODETAG-D.rtt.
ddsperf_run() {
  m=$1 D=$2 t=${3:-} f="$work/dp-$1${3:-}-$2"
  u0=$(udp_out)
  CYCLONEDDS_URI="file://$config" sh -c "timeout 30 ddsperf -i $domain -D $((D + 1)) pong $m > $f.pong 2>&1 & sleep 0.3
    timeout 30 ddsperf -i $domain -D $D ping $m > $f.ping 2>&1; s=\$?; wait; exit \$s" &
  pair=$!; bg="$bg $pair"
  $poller poll "$pair" "$f.threads" 0.1 &
  pp=$!
  wait "$pair" || { cat "$f.ping"; die "ddsperf ping $m failed"; }
  wait "$pp" || die "thread_cpu.py failed on ddsperf"
  bg=$(echo "$bg" | sed "s/ $pair//")
  put "dp_${m}${t}_${D}_udp" $(( $(udp_out) - u0 ))
  # "[pid] t  host:peer size S mean .. 50% Xus .. cnt N" per second; ddsperf prints half the round trip
  awk '/ 50% / && / cnt / {
      for (i = 1; i <= NF; i++) { if ($i == "cnt") c = $(i + 1); if ($i == "50%") h = $(i + 1) }
      sub(/us/, "", h); print ++n, 2 * h, c }' "$f.ping" > "$f.rt"
  put "dp_${m}${t}_${D}_rts" "$(awk '{s += $3} END {print s + 0}' "$f.rt")"
  awk '$1 > 1 {print $2}' "$f.rt" | sort -n | awk '{v[NR] = $1} END {if (NR) print v[int((NR + 1) / 2)]}' > "$f.rtt"
}

# ddsperf_mode MODE [TAG]: a 7 s and a 3 s run, differenced (discovery and the end cancel out);
# puts dp_MODETAG_{rtt,rate,tput,udp,cpu,cs}: rate from the median round trip, tput counted
ddsperf_mode() {
  m0=$1 t=${2:-}
  ddsperf_run "$m0" 7 "$t"; ddsperf_run "$m0" 3 "$t"
  m=$m0$t
  rts=$(( $(get "dp_${m}_7_rts") - $(get "dp_${m}_3_rts") ))
  med=$(cat "$work/dp-$m-7.rtt")
  [ -n "$med" ] && [ "$rts" -gt 1000 ] || { cat "$work/dp-$m-7.ping"; die "ddsperf $m printed no latency"; }
  put "dp_${m}_tput" "$(calc %.0f "$rts / 4")"
  put "dp_${m}_rtt" "$(calc %.1f "$med")"
  put "dp_${m}_rate" "$(calc %.0f "1e6 / $med")"
  put "dp_${m}_udp" "$(calc %.2f "($(get "dp_${m}_7_udp") - $(get "dp_${m}_3_udp")) / $rts")"
  $poller diff "$work/dp-$m-7.threads" "$work/dp-$m-3.threads" "$rts" "dp_$m" > "$work/dp-$m.table" 2>> "$work/results" ||
    die "thread_cpu.py diff failed on ddsperf $m"
  put "dp_${m}_cpu" "$(get "dp_${m}_all_cpu")"
  put "dp_${m}_cs" "$(calc %.2f "$(get "dp_${m}_all_vcs") + $(get "dp_${m}_all_ics")")"
  echo "ddsperf $m: median round trip $(get "dp_${m}_rtt") us -> $(get "dp_${m}_rate") round trips/s; $rts round trips" \
       "differenced ($(get "dp_${m}_tput")/s); per round trip: CPU $(get "dp_${m}_cpu") us, $(get "dp_${m}_cs") context switches," \
       "$(get "dp_${m}_udp") UDP datagrams (ping + pong)"
  cat "$work/dp-$m.table"
}

part_ddsperf() {
  echo "== 2. ddsperf ping/pong on loopback (domain $domain), listener (default) and waitset: 7 s minus 3 s each"
  ddsperf_mode listener
  ddsperf_mode waitset
  # the floor of a request/response step: the faster mode (issue 21)
  for k in rtt rate cpu cs udp; do put "dp_$k" "$(get "dp_listener_$k")"; done
}

# ---- 3. lockstep --------------------------------------------------------------------------------

# lockstep_run LABEL T [FLAGS]: puts LABEL_T_{wall,cpu,cs,step,udp}; the threads in $work/ls-LABEL-T.threads
lockstep_run() {
  label=$1 T=$2; shift 2
  d="$work/ls-$label-$T"; mkdir -p "$d"
  u0=$(udp_out)
  timeout 300 /usr/bin/time -f "$time_fmt" -o "$d/time" "$launch" --domain "$domain" --dds-config "$config" \
    --time lockstep "$@" --set U=0.7 --set T="$T" --set settle_time="$T" --no-plot --out "$d/out" > "$d/log" 2>&1 &
  run=$!; bg="$bg $run"
  $poller poll "$run" "$work/ls-$label-$T.threads" 0.1 &
  pp=$!
  wait "$run" || { tail -5 "$d/log"; die "dock-launch lockstep $label T=$T failed"; }
  bg=$(echo "$bg" | sed "s/ $run//")
  wait "$pp" || die "thread_cpu.py failed on lockstep $label T=$T"
  put "${label}_${T}_udp" $(( $(udp_out) - u0 ))
  read -r wall u s w c <<EOF
$(last_line "$d/time")
EOF
  step=$(sed -n 's/.*run over at step \([0-9]*\).*/\1/p' "$d/log" | tail -n 1)
  put "${label}_${T}_wall" "$wall"; put "${label}_${T}_cpu" "$(calc %.3f "$u + $s")"; put "${label}_${T}_cs" $((w + c))
  put "${label}_${T}_step" "${step:-none}"
  verdict=$(grep -o '"verdict"[^,]*' "$d/out/summary.json" 2>/dev/null | head -1 | sed 's/.*: *//' | tr -d '"\t ')
  # the poller sees each thread until it ends: its sum must be most of what rusage says
  seen=$(awk -F '\t' '{s += $6} END {printf "%.2f", s / 1e9}' "$work/ls-$label-$T.threads")
  tot=$(calc %.2f "$u + $s")
  echo "$label T=$T: wall $wall s, CPU $tot s ($seen s seen per thread in /proc), $((w + c)) context switches" \
       "(all processes), $(get "${label}_${T}_udp") UDP datagrams, last step ${step:-?}, verdict ${verdict:-?}"
  # a run shorter than a second ends between the poller's looks at processes started without
  # dock-launch (the no-recorder lever): its per-thread split is then said to be partial, not
  # fatal (steps/s and CPU per step come from rusage, differenced against the long run)
  if ! awk -v a="$seen" -v b="$tot" 'BEGIN {exit !(a > 0.2 && a <= 1.05 * b && a >= 0.8 * b)}'; then
    awk -v w="$wall" 'BEGIN {exit !(w < 1.0)}' ||
      die "lockstep $label T=$T: the threads seen in /proc ($seen s) do not add up to rusage's $tot s"
    echo "$label T=$T: note: the per-thread split is partial ($seen of $tot s seen in a $wall s run)"
  fi
}

# lockstep_pair LABEL [FLAGS]: T = 20 and T = 2, differenced
lockstep_pair() {
  label=$1; shift
  lockstep_run "$label" 20 "$@"
  lockstep_run "$label" 2 "$@"
  s20=$(get "${label}_20_step"); s2=$(get "${label}_2_step")
  [ "$s20" != none ] && [ "$s2" != none ] || die "lockstep $label: the plant printed no 'run over at step N'"
  steps=$((s20 - s2))
  dw=$(calc %.4f "$(get "${label}_20_wall") - $(get "${label}_2_wall")")
  awk -v d="$dw" 'BEGIN {exit !(d > 0)}' || die "lockstep $label: T=20 took no longer than T=2"
  put "${label}_rate" "$(calc %.0f "$steps / $dw")"
  put "${label}_cpu" "$(calc %.1f "($(get "${label}_20_cpu") - $(get "${label}_2_cpu")) * 1e6 / $steps")"
  put "${label}_cs" "$(calc %.2f "($(get "${label}_20_cs") - $(get "${label}_2_cs")) / $steps")"
  put "${label}_udp" "$(calc %.2f "($(get "${label}_20_udp") - $(get "${label}_2_udp")) / $steps")"
  $poller diff "$work/ls-$label-20.threads" "$work/ls-$label-2.threads" "$steps" "$label" > "$work/ls-$label.table" \
    2>> "$work/results" || die "thread_cpu.py diff failed on lockstep $label"
  echo "$label: $steps steps in $dw s -> $(get "${label}_rate") steps/s; per step: CPU $(get "${label}_cpu") us," \
       "$(get "${label}_cs") context switches ($(get "${label}_all_vcs") voluntary + $(get "${label}_all_ics") involuntary" \
       "in /proc), $(get "${label}_udp") UDP datagrams (all processes)"
  cat "$work/ls-$label.table"
}

part_lockstep() {
  echo "== 3. dock-launch --time lockstep, case F U = 0.7: T = 20 s and T = 2 s, multi-process and --composed"
  lockstep_pair multi
  launch_has --composed || die "dock-launch has no --composed flag (one process, components as threads)"
  lockstep_pair composed --composed
}

# ---- 4. real time -------------------------------------------------------------------------------

# rt_value TEXT KEY: the number after KEY (p50, p99, p99\.9, max) in TEXT, in us (ms and ns converted)
rt_value() {
  echo "$1" | sed -n -E "s/(^|.*[^0-9A-Za-z.])$2[ :=]+([0-9])/\2/p" | awk 'NR == 1 && match($0, /^[0-9]+(\.[0-9]+)?/) {
    v = substr($0, 1, RLENGTH) + 0; u = substr($0, RLENGTH + 1); sub(/^ +/, "", u)
    if (u ~ /^ms/) v *= 1000; else if (u ~ /^ns/) v /= 1000
    printf "%.1f", v }'
}

# parse_rt LOG PREFIX: the plant's final line, e.g.
#   dock-plant: realtime: N periods of 1 ms; latency sensor-to-command p50 X us p99 X us p99.9 X us
#   max X us; deadline misses N; period-start jitter p50 X us p99 X us max X us
parse_rt() {
  line=$(grep 'dock-plant: realtime:' "$1" | tail -n 1)
  [ -n "$line" ] || { tail -3 "$1"; die "dock-plant printed no 'dock-plant: realtime:' line ($1)"; }
  lat=$(echo "$line" | sed -n -E 's/.*(latency[^;]*).*/\1/p')
  jit=$(echo "$line" | sed -n -E 's/.*(jitter[^;]*).*/\1/p')
  misses=$(echo "$line" | sed -n -E 's/.*deadline misses[ :=]+([0-9]+).*/\1/p')
  periods=$(echo "$line" | sed -n -E 's/.*realtime:[ ]*([0-9]+) periods.*/\1/p')
  for k in p50 p99 'p99\.9' max; do
    v=$(rt_value "$lat" "$k")
    [ -n "$v" ] || die "the realtime line has no latency $(echo "$k" | tr -d '\\') (expected '...; latency sensor-to-command p50 X us p99 X us p99.9 X us max X us; deadline misses N; period-start jitter p50 X us p99 X us max X us'): $line"
    put "$2_lat_$(echo "$k" | tr -d '\\.')" "$v"
  done
  for k in p50 p99 max; do
    v=$(rt_value "$jit" "$k")
    [ -n "$v" ] || die "the realtime line has no period-start jitter $k: $line"
    put "$2_jit_$k" "$v"
  done
  [ -n "$misses" ] || die "the realtime line has no 'deadline misses N': $line"
  [ -n "$periods" ] || die "the realtime line has no 'N periods': $line"
  put "$2_misses" "$misses"; put "$2_periods" "$periods"
}

# realtime_run LABEL [FLAGS]: case F over 20 s with a cyclictest started when the plant runs
realtime_run() {
  label=$1; shift
  d="$work/rt-$label"; mkdir -p "$d"
  timeout 120 "$launch" --domain "$domain" --dds-config "$config" --time realtime "$@" \
    --set U=0.7 --set T=20 --set settle_time=20 --no-plot --out "$d/out" > "$d/log" 2>&1 &
  lp=$!; bg="$bg $lp"
  $poller poll "$lp" "$d/threads" 0.2 &
  rpp=$!
  i=0
  until grep -q 'dock-plant: RUNNING' "$d/log" 2>/dev/null; do
    kill -0 "$lp" 2>/dev/null || { wait "$lp" || true; tail -5 "$d/log"; die "dock-launch realtime $label ended before the run began"; }
    i=$((i + 1)); [ $i -le 800 ] || die "dock-plant not RUNNING after 40 s ($label)"
    sleep 0.05
  done
  cyclictest_run "$d/ct.txt"
  wait "$lp" || { tail -5 "$d/log"; die "dock-launch realtime $label failed"; }
  bg=$(echo "$bg" | sed "s/ $lp//")
  wait "$rpp" || die "thread_cpu.py failed on realtime $label"
  $poller share "$d/threads" 20 "$label" >> "$work/results"   # each role's CPU, % of one core over the 20 s
  cyclictest_stats "$d/ct.txt" "ct_$label"
  parse_rt "$d/log" "$label"
  echo "$label: $(grep 'dock-plant: realtime:' "$d/log" | tail -n 1 | sed 's/^dock-plant: //')"
  echo "$label: cyclictest over the same 20 s: p50 $(get "ct_${label}_p50") us, p99 $(get "ct_${label}_p99") us," \
       "p99.9 $(get "ct_${label}_p999") us, max $(get "ct_${label}_max") us, $(get "ct_${label}_late500") later than 500 us"
}

part_realtime() {
  cpu_flags=""; [ -n "$rt_cpus" ] && cpu_flags="--cpu $rt_cpus"
  echo "== 4. dock-launch --time realtime at 1 kHz, case F, 20 s: normal scheduling, then --rt-priority 80 ${cpu_flags}"
  # shellcheck disable=SC2086
  realtime_run normal $cpu_flags
  launch_has --rt-priority || die "dock-launch has no --rt-priority flag (SCHED_FIFO for every node)"
  # shellcheck disable=SC2086
  realtime_run fifo80 --rt-priority 80 $cpu_flags
}

. "$root/bench/bench_dds_more.sh"   # parts 5 (cgroup budgets), 6 (under load), 7 (levers)

for p in $parts; do
  case $p in
    1) part_cyclictest ;;
    2) part_ddsperf ;;
    3) part_lockstep ;;
    4) part_realtime ;;
    5) part_cgroup ;;
    6) part_load ;;
    7) part_levers ;;
    *) die "unknown part $p (1 2 3 4 5 6 7)" ;;
  esac
done

# ---- table --------------------------------------------------------------------------------------

status=0
row() { echo "| $1 | $2 | $3 | $4 |"; }
# verdict EXPR: v = met / not met (and the exit status remembers a miss); not in a subshell
verdict() { if awk "BEGIN {exit !($1)}"; then v=met; else status=2; v="**not met**"; fi; }
nr="not run"
echo
echo "load at end $(cut -d' ' -f1-3 /proc/loadavg)"
skipped=""; for p in 1 2 3 4; do has_part $p || skipped="$skipped $p"; done
[ -z "$skipped" ] || echo "parts NOT run (DOCK_BENCH_PARTS=\"$parts\"):$skipped; their targets are not judged"
echo
row figure measured "baseline / target" result
row --- --- --- ---
if has_part 1; then
  row "cyclictest wake-up latency p50 / p99 / p99.9 / max" "$(get ct_p50) / $(get ct_p99) / $(get ct_p999) / $(get ct_max) us" "the machine's floor" "-"
  row "cyclictest wake-ups later than 500 us / of 1 ms or more" "$(get ct_late500) / $(get ct_late1ms) of $(get ct_n)" "the machine's floor" "-"
else row "cyclictest (machine alone)" "$nr" "" ""; fi
if has_part 2; then
  row "ddsperf median round trip" "$(get dp_rtt) us ($(get dp_rate) round trips/s)" "the DDS floor" "-"
  row "ddsperf CPU / context switches / UDP datagrams per round trip (ping + pong), listener" "$(get dp_cpu) us / $(get dp_cs) / $(get dp_udp)" "the DDS floor" "-"
  row "ddsperf waitset: round trip; CPU / switches / datagrams per round trip" "$(get dp_waitset_rtt) us; $(get dp_waitset_cpu) us / $(get dp_waitset_cs) / $(get dp_waitset_udp)" "a second wake-up per hop" "-"
else row "ddsperf ping/pong" "$nr" "" ""; fi
if has_part 3; then
  for m in multi composed; do
    name="lockstep case F, multi-process"; [ $m = composed ] && name="lockstep case F, --composed"
    rate=$(get ${m}_rate); cpu=$(get ${m}_cpu); cs=$(get ${m}_cs)
    if has_part 2; then
      r=$(get dp_rate); c=$(get dp_cpu)
      verdict "$rate >= 0.5 * $r"; row "$name: steps/s" "$rate = $(calc %.0f "100 * $rate / $r") % of ddsperf's $r round trips/s" ">= 50 %" "$v"
      verdict "$cpu <= 3 * $c"; row "$name: CPU per step (all processes)" "$cpu us = $(calc %.1f "$cpu / $c")x ddsperf's $c us" "<= 3x" "$v"
      row "$name: context switches per step (voluntary + involuntary)" "$cs ($(get ${m}_all_vcs) + $(get ${m}_all_ics))" "ddsperf: $(get dp_cs) per round trip" "-"
      row "$name: UDP datagrams per step" "$(get ${m}_udp)" "ddsperf: $(get dp_udp) per round trip; floor 4 (docs/lockstep.md)" "-"
      row "$name: CPU per step in receive / tev / component threads" "$(get ${m}_all_recv_cpu || echo 0) / $(get ${m}_all_tev_cpu || echo 0) / $(get ${m}_all_own_cpu || echo 0) us" "per role: the table above" "-"
    else
      row "$name: steps/s, CPU, context switches per step" "$rate, $cpu us, $cs" "ddsperf $nr" ""
    fi
    if [ $m = composed ]; then verdict "$rate >= 20000"; row "$name: steps/s" "$rate" ">= 20,000" "$v"; fi
  done
else row "lockstep case F" "$nr" "" ""; fi
if has_part 4; then
  for m in normal fifo80; do
    name="realtime 1 kHz 20 s, normal scheduling"; [ $m = fifo80 ] && name="realtime 1 kHz 20 s, --rt-priority 80"
    row "$name: latency sensor-to-command p50 / p99.9 / max" "$(get ${m}_lat_p50) / $(get ${m}_lat_p999) / $(get ${m}_lat_max) us" "cyclictest alongside: p50 $(get ct_${m}_p50), p99.9 $(get ct_${m}_p999), max $(get ct_${m}_max) us" "-"
    if has_part 2; then
      lim=$(calc %.1f "$(get ct_${m}_p99) + 2 * $(get dp_rtt)")
      verdict "$(get ${m}_lat_p99) <= $lim"; row "$name: latency p99" "$(get ${m}_lat_p99) us" "<= cyclictest p99 $(get ct_${m}_p99) + 2 x $(get dp_rtt) = $lim us" "$v"
    else
      row "$name: latency p99" "$(get ${m}_lat_p99) us" "ddsperf $nr" ""
    fi
    verdict "$(get ${m}_misses) <= $(get ct_${m}_late500)"; row "$name: deadline misses" "$(get ${m}_misses) of $(get ${m}_periods) periods" "<= cyclictest's $(get ct_${m}_late500) wake-ups later than 500 us" "$v"
    row "$name: period-start jitter p50 / p99 / max" "$(get ${m}_jit_p50) / $(get ${m}_jit_p99) / $(get ${m}_jit_max) us" "cyclictest alongside: $(get ct_${m}_p50) / $(get ct_${m}_p99) / $(get ct_${m}_max) us" "-"
  done
else row "realtime case F" "$nr" "" ""; fi
if has_part 5; then
  for r in $cg_roles; do
    row "budget: $r (SCHED_FIFO 50, cpu.rt_period_us 1000)" "fits in $(get cg_${r}_fit) % of one core (uses $(get cg_${r}_use) %)" "no deadline miss beyond the unrestricted run's $(get cg_excess) over cyclictest" "-"
  done
fi
if has_part 6; then
  verdict "$(get load_ls) >= $(get load_dp)"
  row "under stress-ng --cpu 2: rate kept (loaded / alone)" "lockstep $(get load_ls), ddsperf $(get load_dp)" "lockstep slows no more than ddsperf" "$v"
fi
if has_part 7; then
  for l in base no_recorder one_recv_thread hb_1s hb_10ms base_again; do
    row "lever $l: steps/s; CPU, datagrams per step" "$(get lv_${l}_rate); $(get lv_${l}_cpu) us, $(get lv_${l}_udp)" "base, first and last" "-"
  done
fi
exit $status
