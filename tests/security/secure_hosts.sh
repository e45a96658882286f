#!/bin/sh
# The secured stack across the four namespace hosts (issue 10, "Security"): every component on its
# own host (network namespace), with its own identity, grant and config from
# `make-test-pki.sh --hosts` (its host's role config, bound to that namespace's interface by
# DOCK_IFADDR, unicast peers, no multicast, plus <Security>), started by
# `deploy/avionics/netns-hosts.sh run --security-dir`. Case F in lockstep must be dock-sim's byte
# for byte; every link carries RTPS-protected (SRTPS) messages and not one multicast packet.
# Nothing leaves the namespaces this test makes; they are deleted on every exit path.
# Usage: secure_hosts.sh SRC BIN WORK DOMAIN
set -u
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4
NS="$SRC/deploy/avionics/netns-hosts.sh"
PREFIX="dksh$$"
roles="dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder"
. "$SRC/tests/skip.sh"
[ "$(id -u)" -eq 0 ] || dock_skip "network namespaces need root"
for t in ip tcpdump openssl; do
  command -v $t >/dev/null || { echo "FAIL: $t is not installed (scripts/packages/deploy.txt, security.txt)"; exit 1; }
done
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
run_pid=""
# the run is in the background so that a signal to this script is handled at once: it stops the
# run (which tears its hosts down) and deletes whatever is left
trap '[ -n "$run_pid" ] && kill -TERM "$run_pid" 2>/dev/null && wait "$run_pid"; sh "$NS" down "$PREFIX"' EXIT
trap 'exit 1' HUP INT TERM
fail() {
  echo "FAIL: $*"
  for f in "$WORK"/hosts/*.log; do [ -f "$f" ] && { echo "---- $f"; grep -v "deadline missed" "$f" | tail -n 15; }; done
  exit 1
}

sh "$SRC/deploy/security/make-test-pki.sh" --hosts "$WORK/pki" >"$WORK/pki.log" 2>&1 || fail "make-test-pki.sh --hosts: $(cat "$WORK/pki.log")"
# each config is its host's role config (roles.txt: the host whose target wants its unit) plus <Security>
for c in $roles; do
  h=$(sed 's/#.*//' "$SRC/deploy/avionics/roles.txt" | awk -v r="$c" '$1 == r { print "cyclonedds-" $2 ".xml" }')
  [ -n "$h" ] || fail "$c has no host in deploy/avionics/roles.txt"
  sed -n '/<Domain[ >]/,/<\/Domain>/p' "$SRC/deploy/avionics/$h" | sed '1d;$d' >"$WORK/$c.want"
  sed -n '/<Domain[ >]/,/<Security>/p' "$WORK/pki/$c/cyclonedds.xml" | sed '1d;$d' >"$WORK/$c.got"
  cmp -s "$WORK/$c.want" "$WORK/$c.got" || fail "$c's secure config is not $h plus <Security>: $(diff "$WORK/$c.want" "$WORK/$c.got" | head -5)"
  grep -q '<NetworkInterface address="${DOCK_IFADDR' "$WORK/$c.got" && grep -q '<AllowMulticast>false</AllowMulticast>' "$WORK/$c.got" ||
    fail "$c's config is not bound to DOCK_IFADDR without multicast"
  grep -q "<IdentityCertificate>file:$WORK/pki/$c/identity.pem<" "$WORK/pki/$c/cyclonedds.xml" || fail "$c's config has not its own identity"
done

"$BIN/dock-sim" --out "$WORK/sim" >"$WORK/sim.txt" 2>&1 || fail "dock-sim failed"
sh "$NS" run --bin "$BIN" --prefix "$PREFIX" --domain "$DOMAIN" --out "$WORK/hosts" --security-dir "$WORK/pki" \
  --capture --timeout 90 >"$WORK/run.txt" 2>&1 &
run_pid=$!
wait "$run_pid"
rc=$?
run_pid=""
cat "$WORK/run.txt"
[ $rc -eq 0 ] || fail "the secure run on the namespace hosts failed ($rc)"
[ -z "$(ip netns list | grep "^$PREFIX-")" ] || fail "namespaces left behind"
for c in $roles; do
  log=$(echo "$c" | sed 's/^dock-//; s/latch-monitor/monitor/')
  grep -q "^$c: STARTING .*$WORK/pki/$c/cyclonedds.xml" "$WORK/hosts/$log.log" || fail "$c did not run with its own identity"
done
v_sim=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$WORK/sim.txt")
v_dds=$(sed -n 's/^verdict \([A-Z_]*\)$/\1/p' "$WORK/run.txt")
echo "dock-sim: $v_sim; four secure hosts: $v_dds"
[ -n "$v_sim" ] && [ "$v_sim" = "$v_dds" ] || fail "verdicts differ"
cmp "$WORK/sim/trajectory.csv" "$WORK/hosts/run/trajectory.csv" || fail "trajectory.csv differs from dock-sim's"
cmp "$WORK/sim/summary.json" "$WORK/hosts/run/summary.json" || fail "summary.json differs from dock-sim's"
n=$(grep -c "^link [a-z]*: [0-9]* packets, [1-9][0-9]* RTPS, 0 multicast$" "$WORK/run.txt")
[ "$n" -eq 4 ] || fail "expected RTPS and zero multicast on all 4 links"
# RTPS message protection on every link: the first submessage after the 20-byte RTPS header is
# SRTPS_PREFIX (0x33); the clear rest is SPDP and the authentication handshake
for h in gnc chaser target sim; do
  sec=$(tcpdump -n -r "$WORK/hosts/capture-$h.pcap" 'udp and udp[8:4] = 0x52545053 and udp[28] = 0x33' 2>/dev/null | wc -l)
  all=$(tcpdump -n -r "$WORK/hosts/capture-$h.pcap" 'udp and udp[8:4] = 0x52545053' 2>/dev/null | wc -l)
  echo "link $h: $sec of $all RTPS packets protected (SRTPS)"
  [ "$sec" -gt 1000 ] || fail "only $sec of $all RTPS packets on the $h link are SRTPS-protected"
  # and nothing a component says in the clear: no clear packet carries a DATA (0x15) of a user
  # writer (entity kind 0x02/0x03) or a topic name (endpoint discovery). What is left in the clear
  # is SPDP, the handshake, Cyclone's participant messages and, on 0.10.2, the deletion of an
  # endpoint on the non-secure SEDP writer (its GUID only; docs/security.md). A share of protected
  # packets would depend on how long discovery took on a loaded machine.
  clear=$(tshark -o udp.try_heuristic_first:TRUE -r "$WORK/hosts/capture-$h.pcap" -n -T fields -E separator=/t -e rtps.sm.id -e rtps.sm.wrEntityId \
            -e rtps.param.topicName 2>/dev/null |
    awk -F'\t' '$1 !~ /0x33/ && $1 ~ /0x15/ { n = split($2, w, ","); u = $3 != ""
                   for (i = 1; i <= n; i++) if (w[i] ~ /0[23]$/) u = 1
                   if (u) c++ } END { print c + 0 }')
  [ "$clear" -eq 0 ] || fail "$clear clear packets on the $h link carry user data or a topic name"
done
echo "ok: secured case F on 4 namespace hosts, one identity each, = dock-sim byte for byte; SRTPS and 0 multicast on 4 links"
