#!/bin/sh
# A grant that ends mid-run (issue 16, item 7): DDS Security deletes the participant silently, so
# the node says it ahead (a warning at start) and names it when its run fails after it.
# Usage: expiry.sh BIN SRC WORK DOMAIN
set -u
bin=$1 src=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
sh "$src/deploy/security/make-test-pki.sh" --grant-seconds 15 "$work/pki" >"$work/pki.log" 2>&1 ||
  { echo "FAIL: cannot make the PKI"; cat "$work/pki.log"; exit 1; }
"$bin/dock-impedance" --domain "$domain" --dds-config "$work/pki/dock-impedance/cyclonedds.xml" --startup-timeout 20 \
  >/dev/null 2>"$work/impedance.err"
rc=$?
cat "$work/impedance.err"
[ $rc -eq 1 ] || { echo "FAIL: dock-impedance exited $rc, expected 1 (no peers)"; exit 1; }
grep -Eq "^dock-impedance: warning: this node's DDS Security permissions grant expires in [0-9]+ s \(at " "$work/impedance.err" ||
  { echo "FAIL: no warning ahead of the expiry"; exit 1; }
grep -Eq "^dock-impedance: DDS Security: this node's permissions grant expired at .*: its participant was deleted" \
  "$work/impedance.err" || { echo "FAIL: the failure does not name the expiry"; exit 1; }
echo "ok: the grant's expiry was warned about at start and named at the failure"
