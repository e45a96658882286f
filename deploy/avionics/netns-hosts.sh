#!/bin/sh
# Stand up the four avionics hosts as network namespaces on this machine, run one component
# per host over unicast DDS, and tear everything down on every exit path (needs root).
#
#   netns-hosts.sh up PREFIX            make the hosts PREFIX-gnc, -chaser, -target, -sim and the
#                                       switch PREFIX-sw (a bridge), addresses 10.77.0.11-14/24
#   netns-hosts.sh netem PREFIX HOST ARGS...   tc netem on both directions of HOST's link
#                                       (e.g. "loss 5%" or "delay 2ms 1ms"; needs sch_netem)
#   netns-hosts.sh loss PREFIX HOST PCT  drop PCT % of the UDP datagrams HOST sends and receives
#                                       (nftables numgen inside HOST's namespace: works on
#                                       kernels without sch_netem)
#   netns-hosts.sh down PREFIX          delete them (also what every exit path of "run" does)
#   netns-hosts.sh run [options] -- [SCENARIO_FLAG]...
#       --bin DIR        the programs (default: build/bin beside this checkout)
#       --prefix P       namespace prefix, unique per run (default dk$$)
#       --domain N       DDS domain (default 7)
#       --out DIR        recorder output and the logs (required)
#       --time MODE      lockstep (default) or realtime
#       --netem HOST:ARGS   e.g. "chaser:delay 2ms" (tc netem, both directions of that link)
#       --loss HOST:PCT  e.g. "chaser:5": random loss of PCT % both ways on HOST's link
#       --outage HOST:AT:FOR  cut HOST's link (ip link set down) AT s after the plant runs, for FOR s
#       --capture        capture every host's link with tcpdump (DIR/capture-HOST.pcap) and
#                        report RTPS and multicast packet counts per link
#       --timeout S      give up after S seconds (default 120)
#       --plant-flag F   one more flag for dock-plant (repeatable)
#       --security-dir D DDS Security: component C runs with D/C/cyclonedds.xml, its own identity
#                        (dock-keystore host CA D --all, or deploy/security/make-test-pki.sh --hosts D:
#                        the role configs plus <Security>)
#
# Everything stays inside the namespaces: the veth pairs are created inside them (nothing is
# added to the machine's own namespace), IPv6 is off in them (no link-local multicast), and
# DDS runs with deploy/avionics/cyclonedds-ROLE.xml, unicast to the four 10.77.0.x peers.
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
HOSTS="gnc chaser target sim"
addr_of() {
  case $1 in gnc) echo 10.77.0.11 ;; chaser) echo 10.77.0.12 ;; target) echo 10.77.0.13 ;; sim) echo 10.77.0.14 ;; esac
}

down() {
  p=$1
  for h in $HOSTS sw; do
    ip netns pids "$p-$h" 2>/dev/null | while read -r pid; do kill -KILL "$pid" 2>/dev/null; done
    ip netns del "$p-$h" 2>/dev/null
  done
  return 0
}

# Namespaces left by a run that was killed outright (SIGKILL: no trap ran): a prefix is a tag and
# its owner's pid (dk$$, dkun$$), so a namespace of the same tag whose owner is gone is stale. A
# live owner's are never touched; a recycled pid only keeps a stale one for longer.
reap_stale() {
  tag=$(printf '%s' "$1" | sed 's/[0-9]*$//')
  [ -n "$tag" ] || return 0
  ip netns list 2>/dev/null | sed -n "s/^\($tag\([0-9][0-9]*\)\)-sw\( .*\)\{0,1\}$/\1 \2/p" |
    while read -r stale owner; do
      [ "$stale" = "$1" ] && continue
      kill -0 "$owner" 2>/dev/null && continue
      echo "netns-hosts.sh: removing the namespaces of $stale (its run, pid $owner, is gone)" >&2
      down "$stale"
    done
}

up() {
  p=$1
  reap_stale "$p"
  ip netns add "$p-sw" || return 1
  ip netns exec "$p-sw" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
  # the switch: a bridge without an address, snooping or multicast of its own (it would send
  # IGMP reports); the hosts' av0 keep multicast enabled, so a host that multicast would be seen
  ip -n "$p-sw" link add br0 type bridge mcast_snooping 0 || return 1
  ip -n "$p-sw" link set br0 multicast off
  ip -n "$p-sw" link set br0 up
  ip -n "$p-sw" link set lo up
  for h in $HOSTS; do
    ns="$p-$h"
    ip netns add "$ns" || return 1
    ip netns exec "$ns" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
    # both ends are created inside the namespaces: av0 on the host, sw-HOST on the switch
    ip -n "$ns" link add av0 type veth peer name "sw-$h" netns "$p-sw" || return 1
    ip -n "$p-sw" link set "sw-$h" master br0
    ip -n "$p-sw" link set "sw-$h" up
    ip -n "$ns" addr add "$(addr_of "$h")/24" dev av0
    ip -n "$ns" link set av0 up
    ip -n "$ns" link set lo up
  done
  # static neighbours: no ARP needed between the hosts
  for h in $HOSTS; do
    for o in $HOSTS; do
      [ "$h" = "$o" ] && continue
      mac=$(ip -n "$p-$o" -o link show av0 | sed -n 's/.*link\/ether \([0-9a-f:]*\).*/\1/p')
      ip -n "$p-$h" neigh replace "$(addr_of "$o")" lladdr "$mac" dev av0 nud permanent
    done
  done
  return 0
}

netem() {
  p=$1 h=$2
  shift 2
  ip netns exec "$p-$h" tc qdisc replace dev av0 root netem "$@" || return 1
  ip netns exec "$p-sw" tc qdisc replace dev "sw-$h" root netem "$@" || return 1
}

loss() {
  p=$1 h=$2 pct=$3
  ip netns exec "$p-$h" nft -f - <<EOF || return 1
table inet dockloss {
  chain rx { type filter hook input priority 0; meta l4proto udp numgen random mod 100 < $pct counter drop; }
  chain tx { type filter hook output priority 0; meta l4proto udp numgen random mod 100 < $pct counter drop; }
}
EOF
}

loss_report() {
  ip netns exec "$1-$2" nft list table inet dockloss 2>/dev/null |
    sed -n 's/.*counter packets \([0-9]*\).*/\1/p' | paste -sd' ' -
}

# ---- run: the whole stack, one component per host ----
run() {
  bin="$HERE/../../build/bin" prefix="dk$$" domain=7 out="" tmode=lockstep netem_spec="" loss_spec="" capture=0 timeout=120
  plant_flags="" secdir="" outage_spec=""
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    case $1 in
      --bin) bin=$2; shift 2 ;;
      --prefix) prefix=$2; shift 2 ;;
      --domain) domain=$2; shift 2 ;;
      --out) out=$2; shift 2 ;;
      --time) tmode=$2; shift 2 ;;
      --netem) netem_spec=$2; shift 2 ;;
      --loss) loss_spec=$2; shift 2 ;;
      --capture) capture=1; shift ;;
      --timeout) timeout=$2; shift 2 ;;
      --plant-flag) plant_flags="$plant_flags $2"; shift 2 ;;
      --security-dir) secdir=$2; shift 2 ;;
      --outage) outage_spec=$2; shift 2 ;;
      *) echo "netns-hosts.sh: unknown option $1" >&2; return 2 ;;
    esac
  done
  [ $# -gt 0 ] && shift
  [ -n "$out" ] || { echo "netns-hosts.sh: --out DIR is required" >&2; return 2; }
  mkdir -p "$out" || return 1
  RUN_PREFIX=$prefix
  trap 'down "$RUN_PREFIX"' EXIT
  trap 'exit 3' INT TERM
  down "$prefix"
  up "$prefix" || { echo "netns-hosts.sh: cannot create the namespaces" >&2; return 1; }
  if [ -n "$netem_spec" ]; then
    nh=${netem_spec%%:*}
    # shellcheck disable=SC2086
    netem "$prefix" "$nh" ${netem_spec#*:} || { echo "netns-hosts.sh: tc netem failed" >&2; return 1; }
    echo "netem on the $nh link: ${netem_spec#*:}"
  fi
  if [ -n "$loss_spec" ]; then
    loss "$prefix" "${loss_spec%%:*}" "${loss_spec#*:}" || { echo "netns-hosts.sh: nft loss rules failed" >&2; return 1; }
    echo "random loss on the ${loss_spec%%:*} link: ${loss_spec#*:} % of the UDP datagrams each way"
  fi
  env_common="DOCK_PEER_GNC=10.77.0.11 DOCK_PEER_CHASER=10.77.0.12 DOCK_PEER_TARGET=10.77.0.13 DOCK_PEER_SIM=10.77.0.14 CYCLONEDDS_URI="
  cap_pids=""
  if [ $capture -eq 1 ]; then
    for h in $HOSTS; do
      ip netns exec "$prefix-$h" tcpdump -i av0 -n -U -s 128 -w "$out/capture-$h.pcap" 2>"$out/tcpdump-$h.log" &
      cap_pids="$cap_pids $!"
    done
    for h in $HOSTS; do
      i=0
      while ! grep -q "listening on" "$out/tcpdump-$h.log" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
    done
  fi
  # each component's config: its host's role file, or with --security-dir its own secured one
  cfg() { # COMPONENT HOST
    if [ -n "$secdir" ]; then echo "$secdir/$1/cyclonedds.xml"; else echo "$HERE/cyclonedds-$2.xml"; fi
  }
  if [ -n "$secdir" ]; then
    for c in dock-gnc dock-impedance dock-latch-monitor dock-recorder dock-plant; do
      [ -r "$secdir/$c/cyclonedds.xml" ] || { echo "netns-hosts.sh: $secdir/$c/cyclonedds.xml: cannot read it" >&2; return 1; }
    done
  fi
  nodeflags="--domain $domain --time $tmode --startup-timeout 30 --step-timeout 10"
  pids=""
  node() { # HOST LOG PROGRAM FLAGS...
    h=$1 log=$2
    shift 2
    # shellcheck disable=SC2086
    ip netns exec "$prefix-$h" env $env_common DOCK_IFADDR="$(addr_of "$h")" \
      "$@" >"$out/$log.log" 2>&1 &
    pids="$pids $!"
    eval "pid_$log=$!"
  }
  node gnc gnc "$bin/dock-gnc" $nodeflags --dds-config "$(cfg dock-gnc gnc)" "$@"
  node chaser impedance "$bin/dock-impedance" $nodeflags --dds-config "$(cfg dock-impedance chaser)"
  node target monitor "$bin/dock-latch-monitor" $nodeflags --dds-config "$(cfg dock-latch-monitor target)"
  node sim recorder "$bin/dock-recorder" $nodeflags --dds-config "$(cfg dock-recorder sim)" --out "$out/run"
  # shellcheck disable=SC2086
  node sim plant "$bin/dock-plant" $nodeflags --dds-config "$(cfg dock-plant sim)" $plant_flags
  if [ -n "$outage_spec" ]; then
    oh=${outage_spec%%:*} o_rest=${outage_spec#*:}
    o_at=${o_rest%%:*} o_for=${o_rest#*:}
    (
      i=0
      while ! grep -q "dock-plant: RUNNING" "$out/plant.log" 2>/dev/null && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
      sleep "$o_at"
      ip -n "$prefix-$oh" link set av0 down && echo "link $oh down at $(date +%s.%N)" >>"$out/outage.txt"
      sleep "$o_for"
      ip -n "$prefix-$oh" link set av0 up && echo "link $oh up at $(date +%s.%N)" >>"$out/outage.txt"
    ) &
    echo "outage of the $oh link: ${o_for} s, ${o_at} s after the plant runs"
  fi
  echo "started on 4 hosts: dock-gnc@10.77.0.11 dock-impedance@10.77.0.12 dock-latch-monitor@10.77.0.13" \
       "dock-plant+dock-recorder@10.77.0.14 (domain $domain, $tmode)"
  rc=0
  t=0
  for p in $pids; do
    while kill -0 "$p" 2>/dev/null && [ $t -lt $((timeout * 10)) ]; do sleep 0.1; t=$((t + 1)); done
    if kill -0 "$p" 2>/dev/null; then
      echo "netns-hosts.sh: no end within $timeout s; stopping everything" >&2
      rc=1
      break
    fi
    wait "$p" || rc=1
  done
  for p in $pids; do kill -TERM "$p" 2>/dev/null; done
  sleep 0.2
  for p in $pids; do kill -KILL "$p" 2>/dev/null; done
  for l in gnc impedance monitor plant recorder; do
    eval "p=\$pid_$l"
    wait "$p" 2>/dev/null
  done
  if [ $capture -eq 1 ]; then
    for p in $cap_pids; do kill -INT "$p" 2>/dev/null; done
    for p in $cap_pids; do wait "$p" 2>/dev/null; done
    for h in $HOSTS; do
      rtps=$(tcpdump -n -r "$out/capture-$h.pcap" 'udp and udp[8:4] = 0x52545053' 2>/dev/null | wc -l)
      mc=$(tcpdump -n -r "$out/capture-$h.pcap" 'ip multicast or ip6 multicast or ether multicast' 2>/dev/null | wc -l)
      all=$(tcpdump -n -r "$out/capture-$h.pcap" 2>/dev/null | wc -l)
      echo "link $h: $all packets, $rtps RTPS, $mc multicast"
    done
  fi
  for h in $HOSTS; do
    [ -n "$netem_spec" ] && [ "$h" = "${netem_spec%%:*}" ] &&
      ip netns exec "$prefix-$h" tc -s qdisc show dev av0 | sed -n 's/.*\(Sent .* dropped [0-9]*\).*/netem '"$h"' egress: \1/p'
  done
  if [ -n "$loss_spec" ]; then
    echo "dropped on the ${loss_spec%%:*} link (received, sent): $(loss_report "$prefix" "${loss_spec%%:*}")"
  fi
  v=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$out/run/summary.json" 2>/dev/null)
  echo "verdict ${v:-none}"
  return $rc
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case $cmd in
  up) up "$1" || { down "$1"; exit 1; } ;;
  down) down "$1" ;;
  netem) netem "$@" ;;
  loss) loss "$@" ;;
  run) run "$@"; exit $? ;;
  *) sed -n '2,29p' "$0"; exit 2 ;;
esac
