#!/bin/sh
# A cut link longer than the participant lease (issue 10): the Chaser host's link (the
# controller's) goes down for OUTAGE s on the four namespace hosts (participant lease 1 s in the
# role configs), 1 s into a real-time run or 0.3 s into a lockstep one. Lockstep: the plant
# waits at its step for the controller, which rejoins; the run is byte-identical to dock-sim.
# Real time, judged from outside the processes:
#  - the stack rides through: every process ends by itself with status 0, the recorder's
#    trajectory has every row (row k at t = k dt) and its files say the run end is complete;
#  - the plant went to its safe state (zero force rows while the controller was cut off) and
#    applied the controller's fresh commands again afterwards (rows whose cmd_step is k - 1 in the
#    last second of the run);
#  - the middleware's own lines are rate-limited: every log line is the node's ("dock-..."), and
#    no log has more than 5 "cyclone:" lines a second of the run (Cyclone wrote 333 in 1.5 s).
# Both: the middleware's lines rate-limited as below.
# Usage: outage.sh SRC BIN WORK DOMAIN OUTAGE_S [realtime|lockstep]
set -u
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 OUTAGE=$5 MODE=${6:-realtime}
PREFIX="dkot$$"
T=6
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
trap 'sh "$SRC/deploy/avionics/netns-hosts.sh" down "$PREFIX"' EXIT
fail() { echo "FAIL: $*"; for f in "$WORK"/hosts/*.log; do echo "---- $f"; grep -v "note:" "$f" | tail -n 12; done; exit 1; }
at=1
[ "$MODE" = lockstep ] && at=0.3
sh "$SRC/deploy/avionics/netns-hosts.sh" run --bin "$BIN" --prefix "$PREFIX" --domain "$DOMAIN" --out "$WORK/hosts" \
  --time "$MODE" --outage "chaser:$at:$OUTAGE" --timeout 60 -- --set T=$T >"$WORK/run.txt" 2>&1
rc=$?
cat "$WORK/run.txt"
grep -q "link chaser down" "$WORK/hosts/outage.txt" 2>/dev/null && grep -q "link chaser up" "$WORK/hosts/outage.txt" ||
  fail "the link was not cut and restored"
[ $rc -eq 0 ] || fail "the run did not ride through the outage (exit $rc)"
run="$WORK/hosts/run"
middleware_lines_bounded() {
  for f in "$WORK"/hosts/gnc.log "$WORK"/hosts/impedance.log "$WORK"/hosts/monitor.log "$WORK"/hosts/plant.log \
           "$WORK"/hosts/recorder.log; do
    raw=$(grep -cv "^dock-" "$f")
    [ "$raw" -eq 0 ] || fail "$(basename "$f"): $raw lines that are not the node's: $(grep -v "^dock-" "$f" | head -n 2 | tr '\n' ' ')"
    mw=$(grep -c ": cyclone: " "$f")
    [ "$mw" -le $((5 * (T + 4))) ] || fail "$(basename "$f"): $mw middleware lines in a run of $T s"
  done
}
if [ "$MODE" = lockstep ]; then
  "$BIN/dock-sim" --set T=$T --out "$WORK/sim" >/dev/null 2>&1 || fail "dock-sim"
  grep -q "^dock-plant: ActuatorCommand lost at step [0-9]* .*waits" "$WORK/hosts/plant.log" ||
    fail "the plant never lost the controller: the outage did not reach the run"
  grep -q "^dock-plant: ActuatorCommand from dock-impedance alive again" "$WORK/hosts/plant.log" ||
    fail "the controller never came back"
  cmp "$WORK/sim/trajectory.csv" "$run/trajectory.csv" || fail "the run differs from dock-sim's"
  middleware_lines_bounded
  echo "ok: the $OUTAGE s outage ridden through in lockstep: the plant waited, the controller rejoined," \
       "trajectory byte-identical to dock-sim"
  exit 0
fi
# every row, none missing: row k at t = k dt (the run ends at T, or earlier after a capture)
rows=$(($(wc -l <"$run/trajectory.csv") - 1))
gaps=$(awk -F, 'NR > 1 { k = NR - 2; if ($1 < k * 0.001 - 1e-9 || $1 > k * 0.001 + 1e-9) bad++ } END { print bad + 0 }' "$run/trajectory.csv")
[ "$rows" -gt 3000 ] && [ "$gaps" -eq 0 ] || fail "trajectory.csv: $rows rows, $gaps out of step"
grep -q '"run_end":[[:space:]]*"complete' "$run/recording.json" || fail "recording.json does not say the run end is complete"
# the rows: the longest zero-force stretch (F_c, column 14), the controller's commands applied
# again in the last second (cmd_step, column 16, is k - 1)
judged=$(awk -F, -v last="$((rows - 1000))" 'NR > 1 { k = NR - 2; if ($14 == 0) { z++; if (z > zmax) zmax = z } else z = 0
                           if (k >= last && $16 == k - 1) fresh++ }
                  END { printf "zero_stretch=%d fresh_last_s=%d\n", zmax, fresh }' "$run/trajectory.csv")
echo "from the recorded rows: $judged"
fr=${judged#*fresh_last_s=}
[ "$fr" -ge 500 ] || fail "the controller's fresh commands were not applied again after the outage ($judged)"
# the safe state against the cut itself (outage.txt: the link's down and up, host clock; the rows'
# source stamps, truth_rx.csv, the same clock): every row the plant wrote from 12 ms after the
# link went down (5 periods' age bound, as a kill) until it came up applies zero force (cmd_step
# -1, F_c 0), and the controller is obeyed again within 2 s of the link's return (1 s lease + 1 s
# SPDP); the rows between cover the cut (at least 95 % of its milliseconds)
down=$(sed -n 's/^link chaser down at \([0-9.]*\)$/\1/p' "$WORK/hosts/outage.txt")
up=$(sed -n 's/^link chaser up at \([0-9.]*\)$/\1/p' "$WORK/hosts/outage.txt")
cut=$(awk -F, -v down="$down" -v up="$up" '
  FILENAME == ARGV[1] && FNR > 1 { src[$1] = $3 / 1e9; next }
  FNR > 1 { k = FNR - 2; if (!(k in src)) next; w = src[k]
    if (w >= down + 0.012 && w <= up) { n++; if ($16 != -1 || $14 != 0) { bad++; if (!first) first = k } }
    if (w > up && $16 >= 0 && !back) back = w - up }
  END { printf "rows_cut=%d not_zero=%d first_bad=%d back_after_s=%.3f cut_ms=%.0f\n", n, bad, first, back, (up - down) * 1000 }' \
  "$run/truth_rx.csv" "$run/trajectory.csv")
echo "against the link's down and up: $cut"
set -- $(echo "$cut" | tr '=' ' ' | awk '{ print $2, $4, $8, $10 }')
[ "$2" -eq 0 ] || fail "a row applied a command while the link was cut ($cut)"
awk -v n="$1" -v ms="$4" 'BEGIN { exit !(n >= 0.95 * (ms - 12)) }' || fail "the rows do not cover the cut ($cut)"
back_max=2.0
[ -n "${DOCK_SANITIZED:-}" ] && back_max=4.0 # a sanitized build rediscovers more slowly
awk -v b="$3" -v m="$back_max" 'BEGIN { exit !(b > 0 && b <= m) }' || fail "the controller was not obeyed again within $back_max s of the link's return ($cut)"
middleware_lines_bounded
echo "ok: the $OUTAGE s outage ridden through: $judged; middleware lines at most 5 a second:" \
     "$(grep -c ": cyclone: " "$WORK/hosts/impedance.log") in the controller's log"
