#!/bin/sh
# Real time on the namespace hosts with random loss of 5 % of the datagrams both ways on the
# command link (the Chaser host: ProbeSensor in, ActuatorCommand out): the run still latches
# (or aborts safely without contact), and the plant never applies a command older than the
# bound (--max-command-age periods); the stale commands it refused are counted and reported.
# Usage: loss_realtime.sh SRC BIN WORK DOMAIN LOSS_PCT BOUND
set -u
SRC=$1 BIN=$2 WORK=$3 DOMAIN=$4 LOSS=$5 BOUND=$6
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
oldest=$(sed -nE 's/.*oldest applied ([0-9]+) periods.*/\1/p' "$WORK/hosts/plant.log")
late=$(sed -nE 's/.*commands: bound [0-9]+ periods; ([0-9]+) applied late.*/\1/p' "$WORK/hosts/plant.log")
refused=$(sed -nE 's/.* ([0-9]+) refused as older than the bound.*/\1/p' "$WORK/hosts/plant.log")
[ -n "$oldest" ] && [ -n "$refused" ] || fail "no command report from the plant"
[ "$oldest" -le "$BOUND" ] || fail "a command $oldest periods old was applied (bound $BOUND)"
oldest_ms=$(sed -nE 's/.*oldest applied [0-9]+ periods \(([0-9.]+) ms, bound ([0-9.]+) ms\).*/\1 \2/p' "$WORK/hosts/plant.log")
set -- $oldest_ms
[ $# -eq 2 ] && awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }' || fail "a command older than the wall-time bound was applied ($oldest_ms)"
oldest="$oldest periods ($1 ms; bound $BOUND periods, $2 ms)"
[ "$late" -gt 0 ] || fail "no command was late: the loss did not reach the command link"
v=$(sed -n 's/^verdict \([A-Z_]*\)$/\1/p' "$WORK/run.txt")
case $v in
  LATCHED_FIRST_IMPACT | LATCHED_MULTIPLE_IMPACTS) outcome="latched ($v)" ;;
  NO_CAPTURE)
    grep -q "dock-gnc: ABORT" "$WORK/hosts/gnc.log" && grep -q '"contacts":[[:space:]]*0,' "$WORK/hosts/run/summary.json" \
      || fail "NO_CAPTURE without a clean abort"
    outcome="aborted safely before contact" ;;
  *) fail "unsafe outcome: verdict '$v'" ;;
esac
echo "ok: $LOSS % loss on the command link: $outcome; oldest command applied $oldest;" \
     "$late applied late within the bound, $refused refused as stale"
