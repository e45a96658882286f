#!/bin/sh
# --help-params works on every installed program whose --help advertises it, or is not advertised
# there (issue 11, item 4): exit 0 and the parameter table, the same as dock-sim's.
# Usage: help_params_test.sh BUILD_DIR PROGRAM...
set -u
tmp=$(mktemp -d /tmp/dock-helpparams.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
cmake --install "$1" --prefix "$tmp/p" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; exit 1; }
bin=$tmp/p/bin
shift
"$bin/dock-sim" --help-params >"$tmp/ref" 2>&1 && grep -q '^| name |' "$tmp/ref" || { echo "FAIL: dock-sim --help-params: $(head -n 2 "$tmp/ref")"; exit 1; }
bad=0 n=0
for p in "$@"; do
  "$bin/$p" --help 2>&1 | grep -q -- '--help-params' || continue
  n=$((n + 1))
  "$bin/$p" --help-params >"$tmp/out" 2>&1
  rc=$?
  if [ $rc -ne 0 ] || ! cmp -s "$tmp/ref" "$tmp/out"; then
    echo "FAIL: $p advertises --help-params, which exits $rc and prints: $(head -n 2 "$tmp/out")"
    bad=1
  fi
done
[ $bad -eq 0 ] && echo "ok: the $n programs that advertise --help-params print the parameter table"
exit $bad
