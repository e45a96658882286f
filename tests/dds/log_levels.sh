#!/bin/sh
# Faults and noise in the log (issue 10; issue 11: sd-daemon priorities), judged from the lines
# the components write. Each run's stderr is a file that JOURNAL_STREAM names, as systemd names
# the journal, so every component line carries its priority "<N>" (3 fault, 4 warning, 5 notice,
# 6 info).
#   quiet : a fault-free real-time run of case F: every component line has a priority, none is
#           a warning or worse (journalctl -p warning would show nothing); the noise a loaded
#           machine makes (deadline misses, a late command refused) is at notice, as "note:"
#   fault : the controller stopped (SIGSTOP, 1.5 s: longer than the lease; dock-launch would stop
#           the run on a killed one) mid-run: the plant's safe state is a warning, the monitor's
#           FaultReport a fault (priority 3)
#   failures : each line that explains a failure is at error priority (journalctl -p warning shows
#           it; it was at info): a node alone gives up its start ("no ScenarioParams within",
#           then "FAILED"); a node whose config names no interface of this host ("cannot create
#           the DDS participant"); the plant killed mid-run in lockstep ("dock-plant left before
#           the end of the run"); and a lockstep run says nothing at warning or above
# Usage: log_levels.sh MODE BIN_DIR WORK DOMAIN
set -u
mode=$1 bin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
err="$work/launch.err"
: >"$err"
fail() { echo "FAIL: $*"; grep -E "^<[0-5]>" "$err" | head -n 20; exit 1; }
components='dock-(plant|gnc|impedance|latch-monitor|recorder)'
# a longer lease than the default: a loaded test machine's lease lapse is a real warning, and
# this run is about the lines of a run without one
flags="--domain $domain --no-plot --time realtime --lease-ms 500 --out $work/out"
case "$mode" in
  quiet)
    # shellcheck disable=SC2086
    JOURNAL_STREAM=$(stat -c '%d:%i' "$err") "$bin/dock-launch" $flags >/dev/null 2>>"$err" || fail "the run failed"
    n=$(grep -cE "^(<[0-7]>)?$components: " "$err")
    [ "$n" -gt 10 ] || fail "only $n component lines"
    bare=$(grep -E "^$components: " "$err" | head -n 3)
    [ -z "$bare" ] || fail "component lines without a priority: $bare"
    loud=$(grep -E "^<[0-4]>" "$err" | head -n 5)
    [ -z "$loud" ] || fail "a fault-free run logs warnings or faults: $loud"
    notes=$(grep -cE "^<5>$components: note: " "$err")
    echo "ok: $n component lines, all with a priority, none above notice ($notes notes)" ;;
  fault)
    # shellcheck disable=SC2086
    JOURNAL_STREAM=$(stat -c '%d:%i' "$err") "$bin/dock-launch" $flags --set approach=guided --set T=6 >/dev/null 2>>"$err" &
    launch=$!
    i=0
    while [ $i -lt 300 ] && ! { grep -q "dock-plant: RUNNING" "$err" && [ -f "$work/out/launch.pids" ]; }; do
      sleep 0.1; i=$((i + 1))
    done
    imp=$(sed -n 's/^dock-impedance \([0-9]*\)$/\1/p' "$work/out/launch.pids" 2>/dev/null)
    [ -n "$imp" ] || { kill "$launch"; wait "$launch"; fail "the controller never ran"; }
    sleep 0.5
    kill -STOP "$imp"
    sleep 1.5
    kill -CONT "$imp"
    wait "$launch"
    grep -qE "^<4>dock-plant: SAFE: ActuatorCommand lost" "$err" || fail "the plant's safe state is not a warning"
    grep -qE "^<3>dock-latch-monitor: FAULT COMMAND_LOST raised" "$err" || fail "the monitor's fault is not at priority 3"
    echo "ok: the safe state at warning, the FaultReport at fault priority" ;;
  failures)
    js() { stat -c '%d:%i' "$1"; }
    # a lockstep run: nothing at warning or above (deadline notes, at notice, are said only for a
    # stall of 10 deadlines in a row, which the end of a run is while the writers have stopped)
    JOURNAL_STREAM=$(js "$err") "$bin/dock-launch" --domain "$domain" --no-plot --out "$work/out" >/dev/null 2>>"$err" ||
      fail "the lockstep run failed"
    loud=$(grep -E "^<[0-4]>" "$err" | head -n 3)
    [ -z "$loud" ] || fail "a lockstep run says: $loud"
    # alone: the start given up
    e1="$work/alone.err"; : >"$e1"
    JOURNAL_STREAM=$(js "$e1") "$bin/dock-plant" --domain "$domain" --startup-timeout 1 2>>"$e1"
    grep -qE "^<3>dock-plant: no ScenarioParams within 1 s: dock-gnc never appeared" "$e1" || { err=$e1; fail "the start's timeout is not at error priority"; }
    grep -qE "^<3>dock-plant: FAILED \(step" "$e1" || { err=$e1; fail "FAILED is not at error priority"; }
    # a config naming an interface this host does not have
    cfg="$work/no-such-if.xml"
    sed 's/NetworkInterface name="lo"/NetworkInterface name="docknosuch0"/' "$bin/../share/cyclonedds-loopback.xml" >"$cfg"
    grep -q docknosuch0 "$cfg" || fail "cannot make the config"
    e2="$work/noif.err"; : >"$e2"
    JOURNAL_STREAM=$(js "$e2") "$bin/dock-gnc" --domain "$domain" --dds-config "$cfg" 2>>"$e2"
    grep -qE "^<3>dock-gnc: cannot create the DDS participant" "$e2" || { err=$e2; fail "the participant's failure is not at error priority"; }
    # the plant killed mid-run (real time, case F from 15 m: contact far away), the five started as their units start them (no launcher to stop
    # the others): each peer says it vanished (warning), then that it left (error priority)
    e3="$work/kill.err"; : >"$e3"
    pids=""
    for c in gnc impedance latch-monitor recorder plant; do
      extra=""
      [ $c = recorder ] && extra="--out $work/out3"
      # (the plant without timeout(1): its pid is the one to kill)
      to="timeout 60"
      [ $c = plant ] && to=""
      # shellcheck disable=SC2086
      JOURNAL_STREAM=$(js "$e3") $to "$bin/dock-$c" --domain "$domain" --time realtime --set x3_0=15 --set T=20 $extra 2>>"$e3" &
      pids="$pids $!"
      [ $c = plant ] && plant=$!
    done
    i=0
    while [ $i -lt 300 ] && ! grep -q "dock-plant: RUNNING" "$e3"; do sleep 0.1; i=$((i + 1)); done
    grep -q "dock-plant: RUNNING" "$e3" || { kill $pids 2>/dev/null; err=$e3; fail "the plant never ran"; }
    sleep 0.5
    kill -KILL "$plant"
    for p in $pids; do wait "$p"; done
    grep -qE "^<4>dock-[a-z-]+: dock-plant vanished after step" "$e3" || { err=$e3; fail "the plant's vanishing is not a warning"; }
    grep -qE "^<3>dock-[a-z-]+: dock-plant left before the end of the run" "$e3" || { err=$e3; fail "the plant's departure is not at error priority"; }
    echo "ok: the start's timeout, FAILED, the participant's failure and a departure at error priority; a lockstep run says nothing at warning or above" ;;
  *) echo "log_levels.sh: unknown mode $mode"; exit 2 ;;
esac
exit 0
