#!/bin/sh
# Real time on the namespace hosts with random loss of 5 % of the datagrams both ways on the
# command link (the Chaser host: ProbeSensor in, ActuatorCommand out): the run still latches, and the plant never applies a command older than the
# bound (--max-command-age periods); the stale commands it refused are counted and reported.
# Usage: loss_realtime.sh SRC BIN WORK DOMAIN LOSS_PCT BOUND
set -u
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 LOSS=$5 BOUND=$6
DEP_DIR=$(dirname "$0")
PREFIX="dkls$$"
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
trap 'sh "$SRC/deploy/avionics/netns-hosts.sh" down "$PREFIX"' EXIT
sh "$SRC/deploy/avionics/netns-hosts.sh" run --bin "$BIN" --prefix "$PREFIX" --domain "$DOMAIN" --out "$WORK/hosts" \
  --time realtime --loss "chaser:$LOSS" --plant-flag "--max-command-age $BOUND" --timeout 60 >"$WORK/run.txt" 2>&1
rc=$?
cat "$WORK/run.txt"
fail() { echo "FAIL: $*"; for f in "$WORK"/hosts/*.log; do echo "---- $f"; grep -v "deadline missed" "$f" | tail -n 15; done; exit 1; }
[ $rc -eq 0 ] || fail "the run failed ($rc)"
[ -z "$(ip netns list | grep "^$PREFIX-")" ] || fail "namespaces left behind"
drops=$(sed -n 's/^dropped on the chaser link (received, sent): \([0-9]*\) \([0-9]*\)$/\1 \2/p' "$WORK/run.txt")
set -- $drops
[ $# -eq 2 ] && [ "$1" -gt 0 ] && [ "$2" -gt 0 ] || fail "no datagram was dropped: the loss was not applied"
echo "datagrams dropped: $1 received, $2 sent by the Chaser host"
grep -E "dock-plant: (realtime|commands):" "$WORK/hosts/plant.log"
# From outside the plant (issue 10): the recorded rows against the recorder's own log of every
# command and the rows' source timestamps (the middleware's stamp of each row's publication, right
# after the period's decision); the wall-time bound (BOUND + 1 periods) to 0.5 ms.
run="$WORK/hosts/run"
for f in trajectory.csv commands.csv truth_rx.csv; do [ -s "$run/$f" ] || fail "the recorder wrote no $f"; done
tol_ns=500000
[ -n "${DOCK_SANITIZED:-}" ] && tol_ns=2000000 # a sanitized plant takes longer from its decision to the row's write
judged=$(awk -F, -v bound="$BOUND" -v dt_ns=1000000 -v tol_ns="$tol_ns" -f "$DEP_DIR/applied_commands.awk" \
  "$run/commands.csv" "$run/truth_rx.csv" "$run/trajectory.csv") || fail "a command beyond the bound was applied: $judged"
echo "judged from the recorded rows: $judged"
oldest=$(echo "$judged" | sed -n 's/.*oldest=\([0-9]*\) wall_ns=\([0-9]*\).*/\1 periods (\2 ns by the recorder)/p')
late=$(echo "$judged" | sed -n 's/.* late=\([0-9]*\).*/\1/p')
refused=$(echo "$judged" | sed -n 's/.* zero=\([0-9]*\).*/\1/p')
[ -n "$late" ] && [ "$late" -gt 0 ] || fail "no command was late: the loss did not reach the command link"
v=$(sed -n 's/^verdict \([A-Z_]*\)$/\1/p' "$WORK/run.txt")
case $v in
  LATCHED_FIRST_IMPACT | LATCHED_MULTIPLE_IMPACTS) outcome="latched ($v)" ;;
  # the README says case F still latches at 5 % loss: an abort, however safe, is not that
  *) fail "case F did not latch at $LOSS % loss: verdict '$v'" ;;
esac
echo "ok: $LOSS % loss on the command link: $outcome; oldest command applied $oldest;" \
     "$late applied late within the bound, $refused periods at zero force"
