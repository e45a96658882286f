#!/bin/sh
# RTPS on the wire: capture a case-F run with tshark (filter on the RTPS magic, not on ports) in a
# network namespace of the test's own, and check every writer's SEDP announcement (topic and
# type names, reliability, durability, history, deadline, liveliness, data representation) and
# the payloads' encapsulation against docs/conformance.md. The impedance controller is the Fast
# DDS peer, so both vendors' announcements are checked; without Fast DDS or tshark the test fails.
# Usage: wire_check.sh BIN WORK DOMAIN HERE   (runs itself in a network namespace)
set -u
bin=$1 work=$2 domain=$3 here=$4
[ -n "${TSHARK_MISSING:-}" ] && { echo "FAIL: $TSHARK_MISSING"; exit 1; }
[ -n "${IOP_MISSING:-}" ] && { echo "FAIL: $IOP_MISSING (the wire check covers both vendors)"; exit 1; }
[ -x "$bin/../tests/dock-fastdds-impedance" ] || { echo "FAIL: $bin/../tests/dock-fastdds-impedance is not built"; exit 1; }
. "$here/netns.sh"
in_netns "$0" "$@"
rm -rf "$work" && mkdir -p "$work" || exit 1
# discovery and ~1000 periods fit in the first 6000 packets: enough, and quick to dissect
tshark -i lo -q -a packets:6000 -f 'udp and udp[8:4] == 0x52545053' -w "$work/rtps.pcapng" 2>"$work/tshark.err" &
tp=$!
i=0
until grep -q "Capturing on" "$work/tshark.err"; do
  i=$((i + 1)); [ $i -gt 100 ] && { echo "FAIL: tshark did not start"; cat "$work/tshark.err"; kill $tp; exit 1; }
  sleep 0.1
done
export FASTRTPS_DEFAULT_PROFILES_FILE=$here/fastdds-loopback.xml
"$bin/dock-launch" --domain "$domain" --no-plot --replace "dock-impedance=$bin/../tests/dock-fastdds-impedance" \
  --out "$work/run" >"$work/launch.out" 2>"$work/launch.err"
rc=$?
sleep 0.3
kill -INT $tp 2>/dev/null; wait $tp
[ $rc -eq 0 ] || { echo "FAIL: dock-launch exited $rc"; cat "$work/launch.err"; exit 1; }
tail -1 "$work/tshark.err"
tshark -o udp.try_heuristic_first:TRUE -r "$work/rtps.pcapng" -Y 'rtps.sm.wrEntityId == 0x000003c2' -T pdml >"$work/sedp.pdml" 2>/dev/null || exit 1
# payloads: the start (every topic's first samples) and the last periods; PDML is verbose
tshark -o udp.try_heuristic_first:TRUE -r "$work/rtps.pcapng" -Y 'rtps.param.serialize.encap_kind && (frame.number <= 800 || frame.number > 5800)' -T pdml >"$work/user.pdml" 2>/dev/null || exit 1
python3 "$here/wire_check.py" "$work/sedp.pdml" "$work/user.pdml" "$here/../../docs/conformance.md" \
  --optional ThrustCommand --writer ActuatorCommand=0x010f --writer ProbeSensor=0x0110 || exit 1
echo "ok: every writer on the wire announces the documented names and QoS; payloads are XCDR1"
