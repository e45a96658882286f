#!/bin/sh
# Every installed program answers `--opt=value` exactly as `--opt value` (issue 11, item 4:
# getopt_long, common/dock_cli.c): the same exit status and the same output, for one valued
# option of each, given a value its own check refuses (a quick, deterministic answer, exit 2; with
# a hand parser `--opt=value` was an unknown option instead). dock-qos-table takes no valued
# option: its --help must list none. A program installed without a case here fails the test.
# Usage: opt_equals_test.sh BUILD_DIR PROGRAM...
set -u
tmp=$(mktemp -d /tmp/dock-opteq.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
cmake --install "$1" --prefix "$tmp/p" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; exit 1; }
bin=$tmp/p/bin
shift
# PROGRAM: the arguments before the option, the option, its refused value
case_of() {
  case $1 in
    dock-sim) echo "|--bench|0" ;;
    dock-design) echo "|--runs|0" ;;
    dock-explore | dock-explore-mpi) echo "fig6|--threads|0" ;;
    dock-launch) echo "|--timeout|abc" ;;
    dock-doctor) echo "|--listen|0" ;;
    dock-plant | dock-gnc | dock-impedance | dock-latch-monitor) echo "|--domain|999" ;;
    dock-recorder) echo "|--lease-ms|1" ;;
    dock-console) echo "|--ring-mb|0" ;;
    dock-echo) echo "all|--count|0" ;;
    dock-conformance) echo "|--time|bogus" ;;
    dock-replay) echo "|--domain|999" ;;
    dock-keystore) echo "init-ca|--days|0" ;;
    *) return 1 ;;
  esac
}
bad=0 n=0
for p in "$@"; do
  if [ "$p" = dock-qos-table ]; then
    if "$bin/$p" --help | grep -Eq '^ +--[a-z-]+[ =][A-Z]'; then echo "FAIL: $p --help lists a valued option this test does not check"; bad=1; fi
    continue
  fi
  c=$(case_of "$p") || { echo "FAIL: $p is installed but has no --opt=value case here"; bad=1; continue; }
  pre=${c%%|*} rest=${c#*|}
  opt=${rest%%|*} val=${rest#*|}
  # shellcheck disable=SC2086
  "$bin/$p" $pre "$opt=$val" >"$tmp/eq.out" 2>&1; rc_eq=$?
  # shellcheck disable=SC2086
  "$bin/$p" $pre "$opt" "$val" >"$tmp/sp.out" 2>&1; rc_sp=$?
  n=$((n + 1))
  if [ $rc_eq -ne $rc_sp ] || ! cmp -s "$tmp/eq.out" "$tmp/sp.out"; then
    echo "FAIL: $p $pre $opt=$val (exit $rc_eq) and $opt $val (exit $rc_sp) differ:"
    diff "$tmp/sp.out" "$tmp/eq.out" | head -n 6
    bad=1
  elif [ $rc_eq -ne 2 ]; then
    echo "FAIL: $p $opt $val exited $rc_eq, expected 2 (a refused value): $(head -n 2 "$tmp/eq.out")"
    bad=1
  else
    echo "ok: $p $pre $opt=$val as $opt $val: exit 2, $(head -n 1 "$tmp/eq.out")"
  fi
done
[ $bad -eq 0 ] && echo "ok: $n programs answer --opt=value as --opt value"
exit $bad
