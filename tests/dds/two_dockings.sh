#!/bin/sh
# Two dockings on one domain (issue 10): docking ids 1 and 2 run at once on the same DDS domain,
# each in its own partition (dds/dock_qos.h), judged from outside the processes.
#   lockstep : docking 1 at U = 0.7 and docking 2 at the planner's U run together; each
#              trajectory is byte-identical to dock-sim's for its own scenario, and no endpoint of
#              either run matched another docking's (no "matched:" line names a component twice)
#   realtime : docking 2's controller is stopped (SIGSTOP) for 1.5 s (lease 500 ms) while both run; docking 2's
#              plant declares its ActuatorCommand lost (its own watch: the other docking's live
#              controller must not hide the loss), docking 1's plant never does, and docking 1
#              ends with dock-sim's verdict
# Usage: two_dockings.sh MODE BIN_DIR WORK DOMAIN
set -u
mode=$1 bin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do echo "---- $f"; tail -n 12 "$f"; done; exit 1; }
verdict() { sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$1/summary.json"; }
# "matched: TOPIC KIND <-> N peers: a, b, c" lines that name one component twice: in one docking
# each role is one process, so a repeated name is another docking's endpoint matched
twice_matched() {
  grep -o "matched: .*" "$1" | awk -F': ' '{ n = split($3, p, ", "); delete seen
                                           for (i = 1; i <= n; i++) if (seen[p[i]]++) { print; break } }'
}
launch() { # ID OUT ERR FLAGS...
  id=$1 out=$2 err=$3
  shift 3
  "$bin/dock-launch" --domain "$domain" --docking-id "$id" --no-plot --out "$out" "$@" >/dev/null 2>"$err"
}
case "$mode" in
  lockstep)
    "$bin/dock-sim" --set U=0.7 --out "$work/sim1" >/dev/null 2>&1 || fail "dock-sim (docking 1)"
    "$bin/dock-sim" --out "$work/sim2" >/dev/null 2>&1 || fail "dock-sim (docking 2)"
    launch 1 "$work/d1" "$work/d1.err" --set U=0.7 &
    p1=$!
    launch 2 "$work/d2" "$work/d2.err" &
    p2=$!
    wait $p1; r1=$?
    wait $p2; r2=$?
    [ $r1 -eq 0 ] && [ $r2 -eq 0 ] || fail "the two dockings exited $r1 and $r2"
    cmp "$work/sim1/trajectory.csv" "$work/d1/trajectory.csv" || fail "docking 1 differs from dock-sim"
    cmp "$work/sim2/trajectory.csv" "$work/d2/trajectory.csv" || fail "docking 2 differs from dock-sim"
    for d in d1 d2; do
      grep -q "matched: ProbeSensor reader <-> 1 writer: dock-plant" "$work/$d.err" ||
        fail "$d: the controller's ProbeSensor reader did not match its plant alone (the method sees nothing)"
      twice=$(twice_matched "$work/$d.err")
      [ -z "$twice" ] || fail "$d: an endpoint matched another docking's: $twice"
    done
    echo "ok: dockings 1 and 2 on domain $domain both byte-identical to dock-sim; neither matched the other's endpoints" ;;
  realtime)
    "$bin/dock-sim" --set U=0.7 --out "$work/sim1" >/dev/null 2>&1 || fail "dock-sim (docking 1)"
    # a 500 ms lease on both: a loaded test machine's lapse of a 100 ms one is not the claim here
    launch 1 "$work/d1" "$work/d1.err" --time realtime --lease-ms 500 --set U=0.7 --set T=6 &
    p1=$!
    launch 2 "$work/d2" "$work/d2.err" --time realtime --lease-ms 500 --set U=0.05 --set T=6 &
    p2=$!
    i=0
    while [ $i -lt 300 ] && ! { grep -q "^dock-plant: RUNNING" "$work/d2.err" 2>/dev/null && [ -f "$work/d2/launch.pids" ]; }; do
      sleep 0.1; i=$((i + 1))
    done
    imp=$(sed -n 's/^dock-impedance \([0-9]*\)$/\1/p' "$work/d2/launch.pids" 2>/dev/null)
    [ -n "$imp" ] || { kill $p1 $p2 2>/dev/null; wait; fail "docking 2 never ran"; }
    sleep 0.5
    kill -STOP "$imp"
    sleep 1.5
    kill -CONT "$imp"
    wait $p1; r1=$?
    wait $p2; r2=$?
    [ $r1 -eq 0 ] || fail "docking 1 exited $r1"
    grep -q "^dock-plant: SAFE: ActuatorCommand lost" "$work/d2.err" ||
      fail "docking 2's plant did not declare its stopped controller lost (dock-launch exited $r2)"
    grep -q "^dock-plant: SAFE: ActuatorCommand lost" "$work/d1.err" && fail "docking 1's plant lost its controller"
    [ "$(verdict "$work/d1")" = "$(verdict "$work/sim1")" ] ||
      fail "docking 1 verdict '$(verdict "$work/d1")', dock-sim '$(verdict "$work/sim1")'"
    echo "ok: docking 2's stopped controller declared lost by its own plant only (docking 2 exited $r2);" \
         "docking 1 ended $(verdict "$work/d1") as dock-sim" ;;
  *) echo "two_dockings.sh: unknown mode $mode"; exit 2 ;;
esac
exit 0
