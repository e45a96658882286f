#!/bin/sh
# A user's own CYCLONEDDS_URI is used alone: dock-launch adds its loopback file only when nothing
# names a config. Added after a user's config that names an interface (as every real one does),
# Cyclone refused it ("the same interface may not be selected twice") and no program started.
# Here the user's config is the project's loopback file itself (it names lo), through
# CYCLONEDDS_URI, for five processes and for --composed; each run is dock-sim's byte for byte, and
# the launcher says it used the user's config.
# Usage: user_config_alone.sh BIN_DIR SRC WORK DOMAIN
set -u
bin=$1 src=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; tail -n 20 "$work/$run.err" 2>/dev/null; exit 1; }
uri="file://$src/deploy/cyclonedds-loopback.xml"
grep -q 'NetworkInterface name="lo"' "$src/deploy/cyclonedds-loopback.xml" || fail "the user's config must name lo"
"$bin/dock-sim" --out "$work/sim" >/dev/null 2>&1 || fail "dock-sim"
for run in processes composed; do
  flag=""
  [ $run = composed ] && flag=--composed
  # shellcheck disable=SC2086
  CYCLONEDDS_URI=$uri timeout 120 "$bin/dock-launch" --domain "$domain" --no-plot $flag --out "$work/$run" \
    >/dev/null 2>"$work/$run.err" || fail "$run: dock-launch exited $?"
  grep -q "^dock-launch: starting the .* with $uri\$" "$work/$run.err" || fail "$run: the launcher did not say it used the user's config"
  if grep -q "selected twice\|cannot create the DDS participant" "$work/$run.err"; then fail "$run: the config was refused"; fi
  cmp "$work/sim/trajectory.csv" "$work/$run/trajectory.csv" || fail "$run: trajectory differs from dock-sim"
  echo "ok: $run: CYCLONEDDS_URI=$uri alone; trajectory byte-identical to dock-sim"
done
