#!/bin/sh
# --dds-config adds its file to CYCLONEDDS_URI, after it, rather than replacing it (issue 11
# item 4): a node started with CYCLONEDDS_URI a fragment that only turns Cyclone's config trace on,
# plus --dds-config the loopback file, gets both. Judged from Cyclone's behaviour, not only from the
# node's words: the trace file exists (the fragment was applied) and the configuration it dumps has
# the file's loopback settings (AllowMulticast false, MaxAutoParticipantIndex 20; Cyclone's own
# defaults are true and 9); and the node's STARTING line names both. The node has no peers and
# gives up after 1 s (exit 1).
# Usage: dds_config_adds.sh NODE LOOPBACK_XML DOMAIN
set -u
node=$1 file=$2 domain=$3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; cat "$tmp/err"; exit 1; }
frag="<Tracing><Verbosity>config</Verbosity><OutputFile>$tmp/trace.log</OutputFile></Tracing>"
CYCLONEDDS_URI="$frag" "$node" --domain "$domain" --startup-timeout 1 --dds-config "$file" 2>"$tmp/err"
rc=$?
[ $rc -eq 1 ] || fail "exit $rc, expected 1 (no peers within 1 s)"
start=$(grep ": STARTING" "$tmp/err")
case "$start" in *"$frag"*"file://"*"/$(basename "$file")"*) ;; *) fail "the STARTING line does not name the fragment then the file: $start" ;; esac
[ -s "$tmp/trace.log" ] || fail "no Cyclone trace at $tmp/trace.log: the CYCLONEDDS_URI fragment was dropped"
grep -q "config: Domain/General/AllowMulticast/#text: false" "$tmp/trace.log" || fail "the trace's config has not the file's AllowMulticast false"
grep -q "config: Domain/Discovery/MaxAutoParticipantIndex/#text: 20" "$tmp/trace.log" || fail "the trace's config has not the file's MaxAutoParticipantIndex 20"
echo "ok: $start"
echo "ok: Cyclone applied both: its trace (the fragment) shows the file's AllowMulticast false and MaxAutoParticipantIndex 20"
