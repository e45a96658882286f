#!/bin/sh
# The part of install_test.sh that runs with the source and build trees hidden.
# Usage: relocated_run.sh TMP ROOT DOMAIN  (TMP/tree: the in-tree dock-sim's files of case F)
set -u
tmp=$1 root=$2 domain=$3
fail() { echo "FAIL: $*"; exit 1; }
same() { # same DIR_A DIR_B WHAT: byte-identical trajectory.csv and summary.json
  cmp "$1/trajectory.csv" "$2/trajectory.csv" && cmp "$1/summary.json" "$2/summary.json" \
    || fail "$3: files differ from the in-tree dock-sim's"
  echo "ok: $3: trajectory.csv and summary.json byte-identical to the in-tree dock-sim's"
}
scenario=$root/share/impact_docking/scenarios/case_F.ini
[ -r "$scenario" ] || fail "no installed scenario $scenario"

# the outside project, found through the CMake package ...
cmake -S "$tmp/consumer-src" -B "$tmp/consumer-build" -DCMAKE_PREFIX_PATH="$root" >"$tmp/consumer.log" 2>&1 &&
  cmake --build "$tmp/consumer-build" >>"$tmp/consumer.log" 2>&1 || { cat "$tmp/consumer.log"; fail "building the consumer with find_package"; }
"$tmp/consumer-build/dock-consumer" "$scenario" "$tmp/consumer" || fail "dock-consumer (CMake)"
same "$tmp/tree" "$tmp/consumer" "outside project (find_package(ImpactDocking))"

# ... and through pkg-config
PKG_CONFIG_PATH=$root/lib/pkgconfig
for d in "$root"/lib/*/pkgconfig; do [ -d "$d" ] && PKG_CONFIG_PATH=$d; done
export PKG_CONFIG_PATH
flags=$(pkg-config --cflags --libs impact_docking) || fail "pkg-config impact_docking"
# shellcheck disable=SC2086
cc -std=c11 -o "$tmp/consumer-pc" "$tmp/consumer-src/consumer.c" -DDOCK_SCENARIO_DIR="\"x\"" $flags || fail "building the consumer with pkg-config"
"$tmp/consumer-pc" "$scenario" "$tmp/consumer-pc-out" >/dev/null || fail "dock-consumer (pkg-config)"
same "$tmp/tree" "$tmp/consumer-pc-out" "outside project (pkg-config impact_docking)"

# the installed programs: dock-sim, and dock-launch with the config it finds beside itself
"$root/bin/dock-sim" --scenario "$scenario" --out "$tmp/sim" >/dev/null || fail "installed dock-sim"
same "$tmp/tree" "$tmp/sim" "installed dock-sim"
unset CYCLONEDDS_URI
"$root/bin/dock-launch" --domain "$domain" --no-plot --scenario "$scenario" --out "$tmp/dds" >"$tmp/dds.txt" 2>"$tmp/dds.err" \
  || { cat "$tmp/dds.err"; fail "installed dock-launch"; }
grep -qF "starting the processes with $root/share/impact_docking/cyclonedds-loopback.xml" "$tmp/dds.err" \
  || { cat "$tmp/dds.err"; fail "dock-launch did not use the installed loopback config"; }
same "$tmp/tree" "$tmp/dds" "installed dock-launch (5 processes, loopback, domain $domain)"
cat "$tmp/dds.txt"
