#!/bin/sh
# The four components on four namespace hosts (plus the recorder on the sim host) over
# unicast: the lockstep run of case F is dock-sim's, byte for byte, and not one multicast
# packet crosses any link (tcpdump on every host's veth), while RTPS does.
# Usage: four_hosts.sh SRC BIN WORK DOMAIN
set -u
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4
PREFIX="dk4h$$"
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
trap 'sh "$SRC/deploy/avionics/netns-hosts.sh" down "$PREFIX"' EXIT
"$BIN/dock-sim" --out "$WORK/sim" >"$WORK/sim.txt" 2>&1 || { echo "FAIL: dock-sim failed"; exit 1; }
sh "$SRC/deploy/avionics/netns-hosts.sh" run --bin "$BIN" --prefix "$PREFIX" --domain "$DOMAIN" --out "$WORK/hosts" \
  --capture --timeout 60 >"$WORK/run.txt" 2>&1
rc=$?
cat "$WORK/run.txt"
fail() { echo "FAIL: $*"; for f in "$WORK"/hosts/*.log; do echo "---- $f"; grep -v "deadline missed" "$f" | tail -n 15; done; exit 1; }
[ $rc -eq 0 ] || fail "the run on the namespace hosts failed ($rc)"
[ -z "$(ip netns list | grep "^$PREFIX-")" ] || fail "namespaces left behind"
v_sim=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$WORK/sim.txt")
v_dds=$(sed -n 's/^verdict \([A-Z_]*\)$/\1/p' "$WORK/run.txt")
echo "dock-sim: $v_sim; four hosts: $v_dds"
[ -n "$v_sim" ] && [ "$v_sim" = "$v_dds" ] || fail "verdicts differ"
cmp "$WORK/sim/trajectory.csv" "$WORK/hosts/run/trajectory.csv" || fail "trajectory.csv differs from dock-sim's"
cmp "$WORK/sim/summary.json" "$WORK/hosts/run/summary.json" || fail "summary.json differs from dock-sim's"
n=$(grep -c "^link [a-z]*: [0-9]* packets, [1-9][0-9]* RTPS, 0 multicast$" "$WORK/run.txt")
[ "$n" -eq 4 ] || fail "expected RTPS and zero multicast on all 4 links"
# each component really ran on its own host address
grep -q "cyclonedds-chaser.xml" "$WORK/hosts/impedance.log" || fail "dock-impedance did not use the chaser config"
echo "ok: case F on 4 namespace hosts over unicast = dock-sim byte for byte; 0 multicast packets on 4 links"
