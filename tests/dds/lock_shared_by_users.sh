#!/bin/sh
# dock-launch's domain locks are shared by every user of a host: root runs first under umask 022
# (the lock folder used to be made 1755 and its files 0644, so no other user could run
# dock-launch after it), then the user nobody runs on the same domain, and each run completes. A
# lock folder of the test's own (XDG_RUNTIME_DIR), so the host's /tmp/dock-launch is not touched.
# Usage: lock_shared_by_users.sh BIN_DIR WORK DOMAIN
set -u
bin=$1 work=$2 domain=$3
[ "$(id -u)" -eq 0 ] || { echo "FAIL: this test runs as root (it switches to nobody)"; exit 1; }
command -v setpriv >/dev/null || { echo "FAIL: setpriv (util-linux) is needed"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; tail -n 5 "$work"/*.err; exit 1; }
# the programs staged where nobody may run them (a checkout under /root is not): the six and the
# loopback config beside them, as the build tree has them (bin/, share/)
stage=$(mktemp -d /tmp/dock-lock-test-XXXXXX) || fail "no staging folder"
trap 'rm -rf "$stage"' EXIT
chmod 0755 "$stage" && mkdir -p "$stage/bin" "$stage/share" || fail "cannot stage"
for p in dock-launch dock-plant dock-gnc dock-impedance dock-latch-monitor dock-recorder; do
  cp "$bin/$p" "$stage/bin/" || fail "cannot stage $p"
done
cp "$bin/../share/cyclonedds-loopback.xml" "$stage/share/" || fail "cannot stage the loopback config"
chmod -R a+rX "$stage"
bin=$stage/bin
rt="$stage/runtime"
mkdir -p "$rt" "$stage/user" && chmod 0777 "$rt" "$stage/user" || fail "cannot make the folders"
(umask 022; XDG_RUNTIME_DIR=$rt "$bin/dock-launch" --domain "$domain" --no-plot --out "$work/root-run" >/dev/null 2>"$work/root.err") ||
  fail "root's run failed"
ls -ld "$rt/dock-launch" "$rt"/dock-launch/* | sed 's/^/  /'
XDG_RUNTIME_DIR=$rt setpriv --reuid=65534 --regid=65534 --clear-groups sh -c \
  "umask 022; '$bin/dock-launch' --domain $domain --no-plot --out '$stage/user/run'" >/dev/null 2>"$work/user.err" ||
  fail "nobody's run after root's failed: $(grep -m1 'dock-launch:' "$work/user.err")"
[ -s "$stage/user/run/summary.json" ] || fail "nobody's run wrote no summary"
# and a lock file of its own in root's folder (another docking: a new file there)
XDG_RUNTIME_DIR=$rt setpriv --reuid=65534 --regid=65534 --clear-groups sh -c \
  "umask 022; '$bin/dock-launch' --domain $domain --docking-id 2 --no-plot --out '$stage/user/run2'" >/dev/null 2>"$work/user2.err" ||
  fail "nobody's run of docking 2 in root's lock folder failed: $(grep -m1 'dock-launch:' "$work/user2.err")"
echo "ok: root, then nobody (its lock file and one of its own), on domain $domain with one lock folder: every run completes"
