#!/bin/sh
# Every installed program answers --version with exit 0 and "NAME VERSION (git REV)" (issue 11, item 4).
#
# Usage: version_test.sh BIN_DIR VERSION PROGRAM...   (PROGRAM...: every program that must be there)
#        version_test.sh --install BUILD_DIR VERSION PROGRAM...  (installs BUILD_DIR into a
#        temporary prefix first, and checks its bin/)
# Exits 0 when every program is installed and answers, 1 naming each that does not.
set -u
if [ "$1" = "--install" ]; then
  tmp=$(mktemp -d /tmp/dock-version.XXXXXX) || exit 1
  trap 'rm -rf "$tmp"' EXIT
  cmake --install "$2" --prefix "$tmp" >"$tmp.log" 2>&1 || { cat "$tmp.log"; rm -f "$tmp.log"; exit 1; }
  rm -f "$tmp.log"
  shift 2
  set -- "$tmp/bin" "$@"
fi
bin=$1 version=$2
shift 2
bad=0 n=0
for p in "$@"; do
  out=$("$bin/$p" --version 2>&1)
  rc=$?
  n=$((n + 1))
  if [ $rc -ne 0 ] || ! printf '%s\n' "$out" | grep -Eqx "$p $version \(git ([0-9a-f]{7,}(-dirty)?|unknown)\)"; then
    echo "FAIL: $bin/$p --version exited $rc and printed: $out"
    bad=1
  fi
done
# and nothing installed in BIN_DIR escapes the list
for f in "$bin"/*; do
  case " $* " in *" $(basename "$f") "*) ;; *) echo "FAIL: $f is installed but not in the list checked"; bad=1 ;; esac
done
[ $bad -eq 0 ] && echo "ok: $n programs answer --version, e.g. $("$bin/$1" --version)"
exit $bad
