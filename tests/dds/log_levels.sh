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
  *) echo "log_levels.sh: unknown mode $mode"; exit 2 ;;
esac
exit 0
