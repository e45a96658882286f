#!/bin/sh
# One user per role, as installed: the sysusers.d file's users made in a private copy of
# /etc/passwd and /etc/group (bind-mounted over the host's in a mount namespace of this test:
# the host's user database is never touched), a keystore made and handed over with the installed
# `dock-keystore own`, then, as each unit's User=: its own key is readable, every other role's is
# not; `dock-keystore check` passes on the result and on a renewal of one role (its owner kept),
# and fails on a key left to root. Needs root and unshare -m (else a skip).
# Usage: keystore_owners.sh SRC BUILD_DIR
set -u
SRC=$1 BUILD=$2
. "$SRC/tests/skip.sh"
if [ "$(id -u)" != 0 ] || ! unshare -m true 2>/dev/null; then dock_skip "needs root and unshare -m"; fi
if [ "${KO_INSIDE:-}" != 1 ]; then
  tmp=$(mktemp -d) || exit 1
  trap 'rm -rf "$tmp"' EXIT
  chmod 755 "$tmp" # the keystore in it is reached by the roles' users, as /etc/impact_docking is
  DESTDIR=$tmp/root cmake --install "$BUILD" >"$tmp/install.log" 2>&1 || { tail -3 "$tmp/install.log"; echo "FAIL: cmake --install"; exit 1; }
  # the users, as systemd-sysusers makes them on a host, in a copy of this host's database
  mkdir -p "$tmp/db/etc" && cp /etc/passwd /etc/group "$tmp/db/etc/" || exit 1
  sysusers=$(find "$tmp/root" -path '*/sysusers.d/impact-docking.conf')
  systemd-sysusers --root="$tmp/db" "$sysusers" >"$tmp/sysusers.log" 2>&1 || { cat "$tmp/sysusers.log"; echo "FAIL: systemd-sysusers"; exit 1; }
  KO_INSIDE=1 KO_TMP=$tmp unshare -m sh -c "mount --bind '$tmp/db/etc/passwd' /etc/passwd && mount --bind '$tmp/db/etc/group' /etc/group && sh '$0' '$SRC' '$BUILD'"
  exit $?
fi
tmp=$KO_TMP
fail() { echo "FAIL: $*"; exit 1; }
ks_bin=$(find "$tmp/root" -path '*/bin/dock-keystore')
units=$(find "$tmp/root" -name 'dock-*.service' | sort)
ks=$tmp/keystore
"$ks_bin" init-ca "$tmp/ca" >/dev/null 2>&1 && "$ks_bin" host "$tmp/ca" "$ks" --all --loopback >/dev/null 2>&1 || fail "init-ca or host failed"
out=$("$ks_bin" own "$ks" 2>&1) || fail "own: $out"
echo "$out"
"$ks_bin" check "$ks" >"$tmp/check.txt" 2>&1 || fail "check after own: $(cat "$tmp/check.txt")"
n=0
for u in $units; do
  # the unit's role (its program's --security-dir folder ROLE/), run as the unit's User=
  role=$(basename "$u" .service)
  user=$(sed -n 's/^User=//p' "$u")
  group=$(sed -n 's/^Group=//p' "$u")
  grep -q '^ExecStart=.* --security-dir ' "$u" && [ -n "$user" ] && [ -n "$group" ] || fail "$role.service: no User=, Group= or --security-dir"
  getent passwd "$user" >/dev/null || fail "$user: not made by the installed sysusers.d file"
  [ "$(stat -c '%U %a' "$ks/$role")" = "$role 700" ] || fail "$ks/$role is $(stat -c '%U %a' "$ks/$role"), not $role's, 0700"
  as_user() { setpriv --reuid="$user" --regid="$group" --clear-groups "$@"; }
  as_user cat "$ks/$role/identity_key.pem" >/dev/null 2>&1 || fail "$role.service (User=$user) cannot read its role's key"
  for other in $units; do
    o=$(basename "$other" .service)
    [ "$o" = "$role" ] && continue
    as_user cat "$ks/$o/identity_key.pem" >/dev/null 2>&1 && fail "$role.service (User=$user) reads $o's key"
    as_user ls "$ks/$o" >/dev/null 2>&1 && fail "$role.service (User=$user) lists $o's folder"
    n=$((n + 1))
  done
done
# a renewal keeps the folder's owner; a key left to root while its unit's user exists fails check
"$ks_bin" host "$tmp/ca" "$ks" dock-plant --loopback >/dev/null 2>&1 || fail "renewing dock-plant failed"
[ "$(stat -c '%U %a' "$ks/dock-plant" "$ks/dock-plant/identity_key.pem" | tr '\n' ' ')" = "dock-plant 700 dock-plant 600 " ] ||
  fail "the renewed dock-plant folder is $(stat -c '%U %a' "$ks/dock-plant" "$ks/dock-plant/identity_key.pem" | tr '\n' ' ')"
"$ks_bin" check "$ks" >"$tmp/check.txt" 2>&1 || fail "check after a renewal: $(cat "$tmp/check.txt")"
chown root "$ks/dock-gnc/identity_key.pem"
"$ks_bin" check "$ks" >"$tmp/check.txt" 2>&1 && fail "check passed a dock-gnc key that its user cannot read"
grep -q "^dock-gnc: FAIL: identity_key.pem belongs to uid 0, not to dock-gnc" "$tmp/check.txt" || fail "check said: $(cat "$tmp/check.txt")"
echo "ok: each of $(echo "$units" | wc -l) units' users reads its own key and none of the $n others; check passes after own and a renewal, fails on a key left to root"
