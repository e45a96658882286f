#!/bin/sh
# A node that cannot make its participant because its interface is not there yet (a link down,
# an address not yet configured at boot), under --startup-timeout 0 as the installed units run
# it: it keeps trying instead of failing (a unit restarted every 200 ms for that hit systemd's
# start limit), joins once the interface is there, and a SIGTERM ends it with 3 either way.
# Judged from outside the node, in a network namespace of the test's own (only lo): its UDP
# sockets (ss: none while it cannot join, some once it has), its being alive, its exit status.
#   1. dock-impedance with a config naming 10.99.0.1, absent: alive 3 s later, no UDP socket;
#   2. 10.99.0.1 added to lo: within 5 s the node has UDP sockets (its participant);
#   3. SIGTERM: exit 3 within 3 s;
#   4. a second node that never gets its interface: SIGTERM, exit 3 within 3 s.
# Usage: wait_for_interface.sh BIN WORK DOMAIN
set -u
if [ -z "${DOCK_OWN_NETNS:-}" ]; then
  export DOCK_OWN_NETNS=1
  exec unshare -n sh "$0" "$@"
fi
BIN=$1 WORK=$2 DOMAIN=$3
ip link set lo up || { echo "FAIL: cannot bring up lo in the test's namespace"; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
pid=""
trap '[ -n "$pid" ] && kill -KILL $pid 2>/dev/null' EXIT
fail() { echo "FAIL: $*"; tail -n 8 "$WORK"/node*.log; exit 1; }
cat >"$WORK/cyclonedds.xml" <<'XML'
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface address="10.99.0.1"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <Peers><Peer address="10.99.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
XML
export CYCLONEDDS_URI="file://$WORK/cyclonedds.xml"
udp_of() { ss -uanp 2>/dev/null | grep -c "pid=$1,"; }
ends_with() { # PID STATUS WHAT
  i=0
  while kill -0 "$1" 2>/dev/null && [ $i -lt 30 ]; do sleep 0.1; i=$((i + 1)); done
  kill -0 "$1" 2>/dev/null && fail "$3: still running 3 s after SIGTERM"
  wait "$1"; rc=$?
  [ "$rc" -eq "$2" ] || fail "$3: exit $rc after SIGTERM, not $2"
}
"$BIN/dock-impedance" --domain "$DOMAIN" --time realtime --startup-timeout 0 >"$WORK/node1.log" 2>&1 &
pid=$!
sleep 3
kill -0 "$pid" 2>/dev/null || { wait "$pid"; fail "the node ended (exit $?) while its interface was missing"; }
[ "$(udp_of "$pid")" -eq 0 ] || fail "the node has UDP sockets without its interface"
ip addr add 10.99.0.1/32 dev lo || fail "cannot add 10.99.0.1 to lo"
i=0
while [ "$(udp_of "$pid")" -eq 0 ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
n=$(udp_of "$pid")
[ "$n" -gt 0 ] || fail "no UDP socket of the node 5 s after its interface appeared"
echo "the node joined $((i * 100)) ms after its interface appeared ($n UDP sockets)"
kill -TERM "$pid"
ends_with "$pid" 3 "the joined node"
ip addr del 10.99.0.1/32 dev lo || fail "cannot remove 10.99.0.1"
"$BIN/dock-impedance" --domain "$DOMAIN" --time realtime --startup-timeout 0 >"$WORK/node2.log" 2>&1 &
pid=$!
sleep 2
kill -0 "$pid" 2>/dev/null || fail "the second node ended while its interface was missing"
kill -TERM "$pid"
ends_with "$pid" 3 "the node still without its interface"
pid=""
echo "ok: a node waits for its interface under --startup-timeout 0, joins once it is there, and SIGTERM ends it with 3 either way"
