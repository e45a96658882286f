#!/bin/sh
# The installed tree has one man page per program (help2man at build time, cmake/dock_man.cmake)
# and `man -l` renders each without a warning (issue 11, item 4): share/man/man1/PROGRAM.1.gz for
# every PROGRAM and nothing else there; `man --warnings -l` prints nothing on stderr, and the page
# names the program and documents its --version, as its --help does. man and groff missing fail.
# Usage: man_test.sh BUILD_DIR PROGRAM...
set -u
for t in man groff; do command -v $t >/dev/null || { echo "FAIL: $t is not installed (scripts/packages/package.txt)"; exit 1; }; done
tmp=$(mktemp -d /tmp/dock-man.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
cmake --install "$1" --prefix "$tmp/p" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; exit 1; }
shift
dir=$tmp/p/share/man/man1
bad=0 n=0
for p in "$@"; do
  page=$dir/$p.1.gz
  [ -f "$page" ] || { echo "FAIL: no man page $page for $p"; bad=1; continue; }
  MANWIDTH=100 man --warnings -E UTF-8 -l "$page" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  if [ $rc -ne 0 ] || [ -s "$tmp/err" ]; then
    echo "FAIL: man -l $p.1.gz exited $rc, warned: $(head -n 3 "$tmp/err")"; bad=1; continue
  fi
  grep -q "^ *$p - " "$tmp/out" && grep -q -- "--version" "$tmp/out" ||
    { echo "FAIL: $p.1.gz does not name $p or its --version: $(head -n 5 "$tmp/out")"; bad=1; continue; }
  n=$((n + 1))
done
for f in "$dir"/*; do
  case " $* " in *" $(basename "$f" .1.gz) "*) ;; *) echo "FAIL: $f is installed but is no program's page"; bad=1 ;; esac
done
[ $bad -eq 0 ] && echo "ok: $n man pages, one per program, rendered by man -l without a warning"
exit $bad
