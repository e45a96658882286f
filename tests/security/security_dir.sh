#!/bin/sh
# --security-dir DIR (issue 11 item 4): dock-launch gives each process DIR/<its program>/cyclonedds.xml
# (its own identity, permissions, governance and network settings) with no --replace wrappers.
# Judged from outside: each process's STARTING line names its own role's file, the run is
# byte-identical to dock-sim's, --composed is refused (one process cannot hold five identities) and a
# role missing from DIR is named.
# Usage: security_dir.sh BIN PKI WORK DOMAIN
set -u
BIN=$1 PKI=$2 WORK=$3 DOMAIN=$4
fail() { echo "FAIL: $*"; tail -n 12 "$WORK/launch.err" 2>/dev/null; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
for r in dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder; do
  grep -q 'NetworkInterface name="lo"' "$PKI/$r/cyclonedds.xml" || fail "$PKI/$r/cyclonedds.xml is not loopback-only"
done
"$BIN/dock-sim" --set T=3 --out "$WORK/sim" >/dev/null 2>&1 || fail "dock-sim"
timeout 120 "$BIN/dock-launch" --security-dir "$PKI" --domain "$DOMAIN" --no-plot --set T=3 --out "$WORK/out" \
  >"$WORK/launch.out" 2>"$WORK/launch.err" || fail "dock-launch --security-dir exited $?"
for r in dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder; do
  grep -q "^$r: STARTING .*file://[^,]*/$r/cyclonedds.xml\$" "$WORK/launch.err" || fail "$r did not start with its own role's config"
done
cmp "$WORK/sim/trajectory.csv" "$WORK/out/trajectory.csv" || fail "the secured run differs from dock-sim's"
"$BIN/dock-launch" --security-dir "$PKI" --composed --domain "$DOMAIN" --out "$WORK/c" >/dev/null 2>"$WORK/composed.err"
rc=$?
[ $rc -eq 2 ] && grep -q "cannot be --composed" "$WORK/composed.err" || fail "--composed with --security-dir: exit $rc, $(cat "$WORK/composed.err")"
mkdir -p "$WORK/partial" && cp -r "$PKI/dock-gnc" "$WORK/partial/"
timeout 60 "$BIN/dock-plant" --security-dir "$WORK/partial" --domain "$DOMAIN" --startup-timeout 1 >/dev/null 2>"$WORK/partial.err"
rc=$?
# exactly 1 (the node cannot start: common/dock_exit.h), not a crash nor a sanitizer's 86
[ $rc -eq 1 ] && grep -q "^dock-plant: --security-dir: .*/dock-plant/cyclonedds.xml: cannot read it" "$WORK/partial.err" ||
  fail "a role missing from the folder: exit $rc, $(cat "$WORK/partial.err")"
echo "ok: every process started with its own role's config from --security-dir; run byte-identical to dock-sim"
