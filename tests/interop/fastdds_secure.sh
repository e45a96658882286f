#!/bin/sh
# DDS Security across vendors, as docs/conformance.md reports it: Fast DDS 2.9.1 (Debian 12), given
# a dock-keystore role folder (the console's: read-only, every topic), against the secured Cyclone
# stack of the same keystore. Its participant starts secured, but no Cyclone participant
# authenticates it: Fast DDS initiates the handshake (its GUID, a hash of its certificate's
# subject, is the lower) with a DH+MODP-2048-256 public key in raw big-endian bytes, and Cyclone
# 0.10.2 reads that field as ASN.1 (DDS Security 1.1 leaves it open: cyclonedds#1547,
# Fast-DDS#3802). So the peer receives nothing, and the secured stack runs on unharmed. This test
# fails, on purpose, when either vendor's package changes that: then the report is to be redone.
# Usage: fastdds_secure.sh BIN TBIN WORK DOMAIN PROFILE   (runs itself in a network namespace)
set -u
bin=$1 tbin=$2 work=$3 domain=$4 profile=$5
here=$(dirname "$0")
[ -n "${IOP_MISSING:-}" ] && { echo "FAIL: $IOP_MISSING"; exit 1; }
. "$here/netns.sh"
in_netns "$0" "$@"
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; tail -n 5 "$work/fastdds.err"; grep -v "deadline missed" "$work/launch.err" | tail -n 5; exit 1; }
"$bin/dock-keystore" init-ca "$work/ca" >"$work/keystore.txt" 2>&1 &&
  "$bin/dock-keystore" host --loopback "$work/ca" "$work/ks" --all >>"$work/keystore.txt" 2>&1 ||
  { cat "$work/keystore.txt"; echo "FAIL: dock-keystore"; exit 1; }
FASTRTPS_DEFAULT_PROFILES_FILE=$profile DOCK_FASTDDS_SECURITY_DIR=$work/ks/dock-console \
  "$tbin/dock-fastdds-sensors" --domain "$domain" --out "$work/fastdds.csv" --timeout 15 2>"$work/fastdds.err" &
peer=$!
wait_peer_subscribed "$work/fastdds.err" $peer
grep -q "DDS Security with the files of" "$work/fastdds.err" || fail "the Fast DDS peer did not start secured"
timeout 120 "$bin/dock-launch" --security-dir "$work/ks" --domain "$domain" --no-plot --delay-recorder 3 \
  --startup-timeout 20 --out "$work/run" >"$work/launch.out" 2>"$work/launch.err"
rc=$?
wait $peer; prc=$?
[ $rc -eq 0 ] || fail "the secured stack failed beside the Fast DDS peer: dock-launch exit $rc"
grep -q '"verdict"' "$work/run/summary.json" || fail "the secured stack's run has no verdict"
grep -q "timed out; 0 ProbeSensor, 0 LatchSensor, 0 RelNavSensor samples" "$work/fastdds.err" ||
  fail "the Fast DDS peer received sensor samples (exit $prc): the vendors now interoperate secured; redo the report"
why="Begin handshake reply failed: Failed to convert octet sequence to ASN1 integer"
n=$(grep -c "$why" "$work/launch.err")
[ "$n" -gt 0 ] || fail "no Cyclone participant said why the handshake failed ('$why')"
echo "ok: Fast DDS secured got 0 samples; Cyclone: '$why' ($n times); the secured stack ended: $(grep -o '"verdict"[^,]*' "$work/run/summary.json")"
