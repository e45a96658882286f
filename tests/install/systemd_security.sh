#!/bin/sh
# The units as installed, scored by systemd: a DESTDIR install of this build, then
# `systemd-analyze security --offline=true --threshold=40` on every installed dock-*.service. Each
# unit's overall exposure is printed; the test fails if any is above 4.0 (systemd 252 compares
# --threshold with the exposure in tenths: 40 is 4.0, its default 100 is 10.0), above the score
# the unit states in its own comment ("systemd-analyze security scores it N.N": a dropped
# hardening line raises it, by 0.2 to 1.8 for any one of them, far below 4.0), or if the score
# cannot be read. The shipped units scored 8.5 EXPOSED each before their hardening.
# Usage: systemd_security.sh BUILD_DIR
set -u
build=$1
. "$(dirname "$0")/units_lib.sh"
install_units "$build"
bad=0
for u in $units; do
  name=$(basename "$u")
  systemd-analyze security --offline=true --threshold=40 "$u" >"$tmp/$name.txt" 2>&1
  rc=$?
  score=$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\) .*/\1/p' "$tmp/$name.txt")
  [ -n "$score" ] || { cat "$tmp/$name.txt"; fail "$name: no overall exposure in systemd-analyze's output"; }
  echo "$name: exposure $score, stated $(sed -n 's/^# .*systemd-analyze security scores it \([0-9.]*\) .*/\1/p' "$u") ($(sed -n 's/.*Overall exposure level for [^:]*: [0-9.]* \([A-Z]*\).*/\1/p' "$tmp/$name.txt"))"
  # both: systemd's own verdict, and the figure read here (a --threshold that meant something else)
  if [ $rc -ne 0 ] || ! awk -v s="$score" 'BEGIN { exit !(s <= 4.0) }'; then
    grep '✗' "$tmp/$name.txt" | sed 's/^/    /'
    echo "FAIL: $name scores $score, above 4.0 (systemd-analyze exit $rc): the exposures above"
    bad=1
  fi
  stated=$(sed -n 's/^# .*systemd-analyze security scores it \([0-9.]*\) .*/\1/p' "$u")
  if [ -z "$stated" ]; then
    echo "FAIL: $name states no score (# ... systemd-analyze security scores it N.N ...)"; bad=1
  elif ! awk -v s="$score" -v c="$stated" 'BEGIN { exit !(s <= c) }'; then
    grep '✗' "$tmp/$name.txt" | sed 's/^/    /'
    echo "FAIL: $name scores $score, above the $stated its comment states: a hardening setting was lost (the exposures above)"
    bad=1
  fi
done
[ $bad -eq 0 ] || exit 1
echo "ok: every unit at or below 4.0 in systemd-analyze security ($(systemd-analyze --version | head -n 1))"
