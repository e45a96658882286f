#!/bin/sh
# A NaN command and an over-limit command are rejected by the plant, counted, and never
# applied: the trajectory equals the one of the same fault injector without faults.
# Usage: bad_commands.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
flags="--domain $domain --no-plot --set F_c_max=100 --set T=0.5 --replace dock-impedance=$tbin/dock-bad-commander"
# shellcheck disable=SC2086
env -u DOCK_BAD_NAN_AT -u DOCK_BAD_OVER_AT "$bin/dock-launch" $flags --out "$work/clean" >/dev/null 2>"$work/clean.err" ||
  { echo "FAIL: clean run"; cat "$work/clean.err"; exit 1; }
# shellcheck disable=SC2086
DOCK_BAD_NAN_AT=5 DOCK_BAD_OVER_AT=9 "$bin/dock-launch" $flags --out "$work/bad" >/dev/null 2>"$work/bad.err" ||
  { echo "FAIL: faulty run"; cat "$work/bad.err"; exit 1; }
ok=1
grep -E "dock-plant: step 5: .*rejected.*nan" "$work/bad.err" || { echo "FAIL: NaN not reported"; ok=0; }
grep -E "dock-plant: step 9: .*rejected.*(1e\+09|1000000000)" "$work/bad.err" || { echo "FAIL: over-limit not reported"; ok=0; }
grep -E "dock-plant: DONE .* 2 rejected commands" "$work/bad.err" || { echo "FAIL: count not reported"; ok=0; }
grep -E '"rejected_commands":[[:space:]]*2,' "$work/bad/summary.json" || { echo "FAIL: summary count"; ok=0; }
cmp "$work/clean/trajectory.csv" "$work/bad/trajectory.csv" || { echo "FAIL: a bad command was applied"; ok=0; }
[ $ok -eq 1 ] || { cat "$work/bad.err"; exit 1; }
echo "ok: both rejected and counted, trajectory unchanged"
