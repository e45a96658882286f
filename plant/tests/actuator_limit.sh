#!/bin/sh
# The plant's actuator limit is its host's (issue 28, item 7), judged from the recorded F_c
# (trajectory.csv, PlantTruth's). A hostile dock-gnc publishes ScenarioParams with F_c_max = 1e9
# (its own --set only: no other process is given a scenario, so each takes the network's) and the
# controller's place is taken by dock-bad-commander answering every sample with 500 N:
#   own 1000 N (control) : dock-plant --actuator-limit 1000: the 500 N commands are within it and
#                          applied (so the commander does command beyond the limit below)
#   own 100 N            : dock-plant --actuator-limit 100: no row applies more than 100 N (none
#                          applies the 500 N), the commands are refused and counted, and the plant
#                          warns that it keeps its own limit
#   default              : dock-plant with no limit of its own: the parameter table's 10 kN, not
#                          the scenario's 1e9; the commander's 2e4 N are refused
# Usage: actuator_limit.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do echo "---- $f"; tail -n 20 "$f"; done; exit 1; }
# the hostile scenario: dock-gnc's own flags only (dock-launch gives every child the same ones)
printf '#!/bin/sh\nexec "%s/dock-gnc" "$@" --set F_c_max=1e9 --set T=0.5\n' "$bin" >"$work/gnc-1e9"
chmod +x "$work/gnc-1e9"
# [N] the largest |F_c| of the run's rows
peak() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "F_c") c = i; next }
           { v = $c < 0 ? -$c : $c; if (v > m) m = v } END { if (!c) exit 1; printf "%.17g\n", m }' "$1/trajectory.csv"
}
rejected() { sed -n 's/.*"rejected_commands":[[:space:]]*\([0-9]*\).*/\1/p' "$1/summary.json"; }
# run NAME FORCE [PLANT_FLAGS]: the hostile GNC, the bad commander answering FORCE newtons, dock-plant with PLANT_FLAGS
run() {
  name=$1 force=$2 plant_flags=${3:-}
  printf '#!/bin/sh\nexec "%s/dock-plant" "$@" %s\n' "$bin" "$plant_flags" >"$work/plant-$name"
  chmod +x "$work/plant-$name"
  DOCK_BAD_CONST=$force "$bin/dock-launch" --domain "$domain" --no-plot --out "$work/$name" \
    --replace "dock-gnc=$work/gnc-1e9" --replace "dock-impedance=$tbin/dock-bad-commander" \
    --replace "dock-plant=$work/plant-$name" >"$work/$name.out" 2>"$work/$name.err"
  [ -f "$work/$name/trajectory.csv" ] || fail "$name: no trajectory.csv (dock-launch exit $?)"
  grep -q '"F_c_max":[[:space:]]*1000000000' "$work/$name/summary.json" || fail "$name: the run's scenario is not GNC's F_c_max = 1e9"
}
run control 500 "--actuator-limit 1000"
p=$(peak "$work/control") || fail "control: no F_c column"
[ "$p" = 500 ] || fail "control: peak |F_c| $p N, expected the commander's 500 N (applied within a 1000 N limit)"
echo "ok: control: the plant's own limit 1000 N, the commander's 500 N applied (peak |F_c| $p N)"

run own100 500 "--actuator-limit 100"
p=$(peak "$work/own100") || fail "own100: no F_c column"
awk "BEGIN { exit !($p <= 100) }" || fail "own100: peak |F_c| $p N beyond the plant's own limit of 100 N (ScenarioParams said 1e9)"
n=$(rejected "$work/own100")
[ -n "$n" ] && [ "$n" -gt 0 ] || fail "own100: rejected_commands = '$n', expected the 500 N commands refused"
grep -q "dock-plant: .*ScenarioParams asks F_c_max = 1000000000 N, above this plant's actuator limit 100 N (from --actuator-limit)" \
  "$work/own100.err" || fail "own100: the plant did not warn that it keeps its own limit"
echo "ok: own 100 N: peak |F_c| $p N, $n commands refused, the plant warned and kept its own limit"

run default 20000
p=$(peak "$work/default") || fail "default: no F_c column"
awk "BEGIN { exit !($p <= 10000) }" || fail "default: peak |F_c| $p N beyond the table's 10 kN (ScenarioParams said 1e9)"
grep -q "above this plant's actuator limit 10000 N (from the parameter table's default)" "$work/default.err" ||
  fail "default: the plant did not name the table's default as its limit"
echo "ok: no limit of its own: the table's 10 kN kept (peak |F_c| $p N), GNC's 1e9 refused"
exit 0
