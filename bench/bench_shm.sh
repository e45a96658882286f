#!/bin/sh
# Cyclone DDS 0.10.2 shared memory (iceoryx) against UDP on loopback, side by side in one run
# (docs/shared-memory.md):
#  1. a participant with SharedMemory enabled and no RouDi: does it block?
#  2. ddsperf ping/pong, UDP (deploy/cyclonedds-loopback.xml) and SHM (deploy/cyclonedds-shm.xml),
#     topic KS (a sequence: not fixed-size) and K32 (fixed-size), pinned on two cores and on one:
#     median round trip, round trips, CPU and context switches per round trip, UDP datagrams per
#     round trip (counted in a network namespace of this run alone) and the endpoints Cyclone put
#     on iceoryx (Tracing category shm);
#  3. dock-launch --time realtime, case F, 20 s, on both configs back to back: the plant's realtime
#     line, UDP datagrams per period, the stack's endpoints on iceoryx.
# Needs root (network namespace), iox-roudi (iceoryx), ddsperf (cyclonedds-tools), ip (iproute2),
# /usr/bin/time (time); RouDi must not be running already (this script starts and stops its own
# with deploy/iox-roudi.toml). Every process is bounded by timeout; nothing leaves the namespace's lo.
# About 75 s. Exit 3 if a tool is missing or a step fails.
set -eu
cd "$(dirname "$0")/.."
root=$PWD
die() { echo "bench_shm: $*"; exit 3; }
need() { command -v "$1" >/dev/null 2>&1 || die "$1 not found (apt-get install $2; see scripts/packages/bench.txt)"; }
need iox-roudi iceoryx
need ddsperf cyclonedds-tools
need ip iproute2
need taskset util-linux
need python3 python3
[ -x /usr/bin/time ] || die "/usr/bin/time not found (apt-get install time)"
[ "$(id -u)" = 0 ] || die "needs root (it makes a network namespace)"
pgrep -x iox-roudi >/dev/null && die "a RouDi is already running: this script starts and stops its own"
[ -x build/bin/dock-launch ] || { cmake -S . -B build >/dev/null && cmake --build build -j2 >/dev/null; }

DUR=${SHM_BENCH_SECONDS:-5}
domain=${DOCK_BENCH_DOMAIN:-79}
work=$(mktemp -d)
ns=dockshm$$
roudi_pid=""
bg_pids=""
iox_before=$(ls -d /tmp/iceoryx_rt_* 2>/dev/null || true)
cleanup() {
  for p in $bg_pids; do kill -TERM "$p" 2>/dev/null && sleep 2; done   # before RouDi: let them leave it
  if [ -n "$roudi_pid" ]; then kill -TERM "$roudi_pid" 2>/dev/null || true; wait "$roudi_pid" 2>/dev/null || true; fi
  ip netns del "$ns" 2>/dev/null || true
  # every iceoryx client leaves /tmp/iceoryx_rt_<pid>_<time>{,.lock}: remove those this run made
  for f in /tmp/iceoryx_rt_*; do
    [ -e "$f" ] || continue
    case " $(echo $iox_before) " in *" $f "*) continue ;; esac
    pid=$(echo "$f" | sed 's|/tmp/iceoryx_rt_\([0-9]*\)_.*|\1|')
    kill -0 "$pid" 2>/dev/null || rm -f "$f"
  done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 3' INT TERM

ip netns add "$ns" && ip -n "$ns" link set lo up || die "cannot make network namespace $ns"
# Start a DDS process with SIGTERM, SIGINT and SIGHUP blocked (the mask is inherited by every thread,
# iceoryx's included). ddsperf creates its participant (and so iceoryx's threads) before it blocks
# these signals for its sigwait thread, and at its end it sends itself SIGTERM: without this, an
# iceoryx thread takes that signal and the process dies without leaving RouDi (exit 143, files left
# in /tmp, and RouDi can deadlock freeing the dead process's ports). timeout's SIGTERM still
# reaches ddsperf's sigwait thread and ends it cleanly.
blocksig='import os, signal, sys
signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGTERM, signal.SIGINT, signal.SIGHUP})
os.execvp(sys.argv[1], sys.argv[1:])'
udp_out() { ip netns exec "$ns" awk '/^Udp:/ && $2 ~ /^[0-9]/ {print $5}' /proc/net/snmp; }
udp_cfg="file://$root/deploy/cyclonedds-loopback.xml"
shm_cfg="file://$root/deploy/cyclonedds-shm.xml"
trace_frag() { # file prefix -> Cyclone config fragment logging the shm category per process
  printf '<Tracing><Category>shm</Category><OutputFile>%s-${CYCLONEDDS_PID}.log</OutputFile></Tracing>' "$1"
}

echo "== machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== iceoryx $(dpkg-query -W -f='${Version}' iceoryx 2>/dev/null), libddsc $(dpkg-query -W -f='${Version}' libddsc0debian 2>/dev/null)"

no_roudi() {
  echo "== 1. SharedMemory enabled, no RouDi running: ddsperf -D 1 under timeout 3"
  rc=0
  CYCLONEDDS_URI=$shm_cfg timeout -k 2 3 ip netns exec "$ns" ddsperf -i "$domain" -D 1 pong > "$work/noroudi.txt" 2>&1 || rc=$?
  echo "exit status $rc ($( [ "$rc" = 124 ] && echo 'blocked until timeout' || echo 'did not block')); it printed: $(head -c 300 "$work/noroudi.txt" | tr '\n' ' ' | sed 's/\x1b\[[0-9;]*m//g')"
}

start_roudi() {
  timeout 300 iox-roudi -c "$root/deploy/iox-roudi.toml" -l info > "$work/roudi.log" 2>&1 &
  roudi_pid=$!
  i=0
  until grep -q 'RouDi is ready' "$work/roudi.log" 2>/dev/null; do
    i=$((i + 1)); [ $i -le 50 ] || { cat "$work/roudi.log"; die "RouDi not ready after 5 s"; }
    sleep 0.1
  done
  echo "RouDi ready: $(grep -c 'Reserving.*successful' "$work/roudi.log" 2>/dev/null || true) segments; /dev/shm: $(ls /dev/shm | tr '\n' ' ')($(du -sh /dev/shm | cut -f1) used); /tmp: $(ls /tmp | grep -E 'roudi|iox' | tr '\n' ' ')"
}

stop_roudi() {
  kill -TERM "$roudi_pid"; wait "$roudi_pid" 2>/dev/null || true; roudi_pid=""
  echo "RouDi stopped with SIGTERM; left in /dev/shm: [$(ls /dev/shm | tr '\n' ' ')]; in /tmp: [$(ls /tmp | grep -E '^roudi|^iox-' | tr '\n' ' ')] and $(ls /tmp | grep -c '^iceoryx_rt_' || true) client files iceoryx_rt_* (removed at exit)"
  grep -v -E 'Reserving|ready|Log level' "$work/roudi.log" | sed 's/\x1b\[[0-9;]*m//g' | sort | uniq -c | sort -rn | head -5 | sed 's/^/  roudi: /'
}

# ping_pong LABEL CONFIG TOPIC PINGCPU PONGCPU [DDSPERF FLAGS] -> one result row in $work/rows
ping_pong() {
  label=$1 cfg=$2 topic=$3 c1=$4 c2=$5; shift 5
  d="$work/$label"; mkdir -p "$d"
  uri="$cfg,$(trace_frag "$d/trace")"
  a=$(udp_out)
  CYCLONEDDS_URI=$uri timeout -k 3 $((DUR + 10)) ip netns exec "$ns" python3 -c "$blocksig" /usr/bin/time -f '%U %S %w %c' -o "$d/pong.time" \
    taskset -c "$c2" ddsperf "$@" -T "$topic" -i "$domain" -D $((DUR + 1)) pong waitset > "$d/pong.txt" 2>&1 &
  pp=$!
  bg_pids="$bg_pids $pp"
  sleep 0.3
  CYCLONEDDS_URI=$uri timeout -k 3 $((DUR + 10)) ip netns exec "$ns" python3 -c "$blocksig" /usr/bin/time -f '%U %S %w %c' -o "$d/ping.time" \
    taskset -c "$c1" ddsperf "$@" -T "$topic" -i "$domain" -D "$DUR" ping waitset > "$d/ping.txt" 2>&1 ||
    { cat "$d/ping.txt"; die "ddsperf ping failed ($label)"; }
  wait "$pp" || { cat "$d/pong.txt"; die "ddsperf pong failed ($label)"; }
  bg_pids=$(echo "$bg_pids" | sed "s/ $pp//")
  b=$(udp_out)
  # lines "[pid] t  host:peerpid size S mean .. 50% Xus .. cnt N": keep the remote peer's (with -L
  # the ping process also answers its own pings); the median of the per-second medians skips the
  # first report (discovery, warm-up); round trips are the sum of cnt
  awk '/ 50% / && / cnt / {
      self = $1; gsub(/\[|\]/, "", self); peer = $3; sub(/.*:/, "", peer)
      if (peer == self) next
      for (i = 1; i <= NF; i++) { if ($i == "cnt") c = $(i + 1); if ($i == "50%") h = $(i + 1) }
      sub(/us/, "", h); print ++n, 2 * h, c }' "$d/ping.txt" > "$d/rt.txt"
  med=$(awk '$1 > 1 {print $2}' "$d/rt.txt" | sort -n | awk '{v[NR] = $1} END {if (NR) print v[int((NR + 1) / 2)]}')
  rt=$(awk '{s += $3} END {print s + 0}' "$d/rt.txt")
  [ -n "$med" ] && [ "$rt" -gt 0 ] || { cat "$d/ping.txt"; die "ddsperf printed no round trip to its peer ($label)"; }
  # /usr/bin/time -o: the figures are the last line (a "Command exited with ..." line may precede it)
  read -r pu ps pw pc <<EOF
$(tail -n 1 "$d/ping.time")
EOF
  read -r qu qs qw qc <<EOF
$(tail -n 1 "$d/pong.time")
EOF
  awk -v l="$label" -v med="$med" -v rt="$rt" -v dg=$((b - a)) -v cpu="$pu $ps $qu $qs" -v cs="$pw $pc $qw $qc" 'BEGIN {
    split(cpu, p, " "); split(cs, q, " ")
    printf "%s %.1f %d %.1f %.2f %.2f\n", l, med, rt, (p[1] + p[2] + p[3] + p[4]) * 1e6 / rt,
      (q[1] + q[2] + q[3] + q[4]) / rt, dg / rt }' >> "$work/rows"
  printf '%s' "$(cat "$d"/trace-*.log 2>/dev/null | grep -o "\(Writer\|Reader\)'s topic name will be DDS:Cyclone:[A-Za-z0-9_]*" |
    sed "s/'s topic name will be DDS:Cyclone:/ /" | sort | uniq -c | awk '{printf "%s%s %s x%d", (NR > 1 ? ", " : ""), $2, $3, $1}')" > "$d/iox"
}

ddsperf_side_by_side() {
  echo "== 2. ddsperf ping/pong, $DUR s each, in namespace $ns: UDP and SHM side by side"
  echo "   (ddsperf's endpoints ignore their own participant unless -L, and Cyclone 0.10.2 never puts such an"
  echo "   endpoint on iceoryx; its pong reader is KEEP_ALL unless -k N; with -L the ping process also answers"
  echo "   its own pings: two pongs of the same key from two writers, which KEEP_LAST 1 may overwrite; so the"
  echo "   comparison uses -L -k 2 on both; udp-plain is today's bench_dds.sh way, without -L)"
  : > "$work/rows"
  ping_pong udp-plain-2cores "$udp_cfg" KS 0 1
  for cpus in "0 1 2cores" "1 1 1core"; do
    set -- $cpus
    for topic in KS K32; do
      [ "$3" = 1core ] && [ "$topic" = K32 ] && continue
      ping_pong "udp-$topic-$3" "$udp_cfg" "$topic" "$1" "$2" -L -k 2
      ping_pong "shm-$topic-$3" "$shm_cfg" "$topic" "$1" "$2" -L -k 2
    done
  done
  echo
  echo "| run | median round trip | round trips | CPU per round trip (ping+pong) | context switches per round trip | UDP datagrams per round trip | endpoints on iceoryx (both processes) |"
  echo "|---|---|---|---|---|---|---|"
  while read -r label med rt cpu cs dg; do
    echo "| $label | $med us | $rt | $cpu us | $cs | $dg | $(cat "$work/$label/iox") |"
  done < "$work/rows"
  echo
}

# stack LABEL CONFIGFILE: dock-launch realtime case F, T = 20 s
stack() {
  label=$1 xml=$2
  d="$work/stack-$label"; mkdir -p "$d"
  # the same config plus Tracing of the shm category, one log per process
  sed "s|</Domain>|$(trace_frag "$d/trace" | sed 's/[&|]/\\&/g')</Domain>|" "$xml" > "$d/config.xml"
  a=$(udp_out)
  rc=0
  timeout 120 ip netns exec "$ns" /usr/bin/time -f '%U %S %w %c' -o "$d/time" \
    "$root/build/bin/dock-launch" --domain "$domain" --dds-config "$d/config.xml" --time realtime \
    --set U=0.7 --set T=20 --set settle_time=20 --no-plot --startup-timeout 10 --timeout 100 --out "$d/out" \
    > "$d/log" 2>&1 || rc=$?
  b=$(udp_out)
  iox=$(cat "$d"/trace-*.log 2>/dev/null | grep -o "\(Writer\|Reader\)'s topic name will be DDS:Cyclone:[A-Za-z0-9_]*" |
    sed "s/'s topic name will be DDS:Cyclone:/ /" | sort | uniq -c | awk '{printf "%s%s %s x%d", (NR > 1 ? ", " : ""), $2, $3, $1}')
  echo "$label: endpoints on iceoryx: ${iox:-none}"
  if [ "$rc" != 0 ]; then
    echo "$label: dock-launch FAILED (exit $rc) after $(tail -n 1 "$d/time" | awk '{print $1 + $2}') s of CPU; its first complaints:"
    grep -E 'FAULT|ABORT|no [A-Za-z]+ within|warning: after|exited with status|FAILED' "$d/log" | head -6 | cut -c1-220 | sed 's/^/  /'
    [ "$label" = shm ] && return 0
    die "dock-launch ($label) failed"
  fi
  line=$(grep 'dock-plant: realtime:' "$d/log" | sed 's/.*dock-plant: //') || { tail -5 "$d/log"; die "no realtime line ($label)"; }
  periods=$(echo "$line" | sed -n 's/^realtime: \([0-9]*\) periods.*/\1/p')
  read -r u s w c <<EOF
$(tail -n 1 "$d/time")
EOF
  echo "$label: $line"
  echo "$label: verdict $(grep -o '"verdict":[[:space:]]*"[A-Z_]*"' "$d/out/summary.json" | head -1 | sed 's/.*:[[:space:]]*//')"
  awk -v dg=$((b - a)) -v n="$periods" -v u="$u" -v s="$s" -v w="$w" -v c="$c" -v l="$label" 'BEGIN {
    printf "%s: %.1f UDP datagrams per period, CPU %.0f us per period, %.1f context switches per period (all processes)\n",
      l, dg / n, (u + s) * 1e6 / n, (w + c) / n }'
}

stack_back_to_back() {
  echo "== 3. dock-launch --time realtime, case F U = 0.7, 20 s, in namespace $ns: SHM then UDP"
  stack shm deploy/cyclonedds-shm.xml
  stack udp deploy/cyclonedds-loopback.xml
}

no_roudi
echo "== RouDi: iox-roudi -c deploy/iox-roudi.toml"
start_roudi
ddsperf_side_by_side
[ "${SHM_BENCH_NO_STACK:-0}" = 1 ] || stack_back_to_back
stop_roudi
echo "== load at end $(cut -d' ' -f1-3 /proc/loadavg)"
