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
# the physics (columns 1-15) is the fault-free run's; the rows of steps 5 and 9 say, from the
# recorded file, that the actuator held the commands of steps 4 and 8 (cmd_step, column 16)
cut -d, -f1-15 "$work/clean/trajectory.csv" >"$work/clean.phys"
cut -d, -f1-15 "$work/bad/trajectory.csv" >"$work/bad.phys"
cmp "$work/clean.phys" "$work/bad.phys" || { echo "FAIL: a bad command was applied"; ok=0; }
held=$(awk -F, 'NR == 7 || NR == 11 { printf "%s ", $16 }' "$work/bad/trajectory.csv")
[ "$held" = "4 8 " ] || { echo "FAIL: rows 5 and 9 held cmd_step '$held', expected '4 8'"; ok=0; }
[ $ok -eq 1 ] || { cat "$work/bad.err"; exit 1; }
echo "ok: both rejected and counted, trajectory unchanged"
