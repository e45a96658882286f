#!/bin/sh
# Hostile commands on the bus (issue 16, items 1 and 3), judged from outside the plant: its exit
# status, the recorded rows (trajectory.csv, column 14 is F_c) and its summary.
#   steps-lockstep  : after the answer to step 5, commands for steps k + 1e9, k - 1e9, INT64_MAX,
#                     INT64_MIN, -1, k + 1 and a duplicate of k, all 50 N: none is applied (the
#                     trajectory equals the fault-free one) and all 7 are counted, plus the real
#                     answer to step 6 when the malformed one took its place (the row says which)
#   steps-realtime  : the same at step 200 in real time: the plant survives (exit 0), no row has
#                     the 50 N of a hostile command, at least 7 refusals counted
#   flood           : the controller writes every command 7 times (a bounded flood, issue 16 item 5):
#                     the plant detects it, the recorder gets its FaultReport INPUT_FLOOD, and the
#                     duplicates are refused (the trajectory equals the fault-free one)
#   second-writer   : a second ActuatorCommand writer answering every sample with 50 N next to the
#                     real controller: its commands are refused and reported, the trajectory is
#                     dock-sim's (lockstep)
#   second-writer-realtime : the same in real time: refused and reported, no row applies 50 N
#   second-writer-lapse : lockstep, the second writer matched (answering 600 ms late); then the real
#                     controller is stopped (SIGSTOP) 1.2 s, its 100 ms lease lapses, and continued: the second writer
#                     must not take over (the trajectory is dock-sim's, the run completes)
#   forged-status   : a second LatchStatus writer forges run_complete before contact: never obeyed
#   forged-status-guided : the same in a guided approach, where dock-gnc's thrust follows the status
#   prestart-writer : lockstep; a writer of ActuatorCommand in a participant of its own that
#                     publishes no health (dock-bad-commander DOCK_BAD_SPLIT), answering every step
#                     with 50 N and writing step 0's before the plant asks (the first writer heard),
#                     present before the stack starts: it never commands the actuator
#                     (the trajectory is dock-sim's), it is refused and reported
#   postlapse-writer : lockstep; the real controller stopped 1.2 s (its lease lapses), and a new
#                     writer as above joins during the stop: it is never obeyed, the controller is
#                     again once it continues (the trajectory is dock-sim's)
#   twelve-writers-lapse : lockstep; twelve writers as above join beside the real controller (more
#                     than any refusal ring), which then lapses: none takes over
# Usage: hostile_commands.sh MODE BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
mode=$1 bin=$2 tbin=$3 work=$4 domain=$5
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do echo "---- $f"; tail -n 25 "$f"; done; exit 1; }
rejected() { sed -n 's/.*"rejected_commands":[[:space:]]*\([0-9]*\).*/\1/p' "$1/summary.json"; }
no_50N_row() { awk -F, 'NR > 1 && ($14 == 50 || $14 == -50) { bad++ } END { exit bad > 0 }' "$1/trajectory.csv"; }
inject="--replace dock-impedance=$tbin/dock-bad-commander"
case "$mode" in
  steps-lockstep)
    flags="--domain $domain --no-plot --set F_c_max=100 --set T=0.5 $inject"
    # shellcheck disable=SC2086
    env -u DOCK_BAD_STEPS_AT "$bin/dock-launch" $flags --out "$work/clean" >/dev/null 2>"$work/clean.err" || fail "clean run"
    # shellcheck disable=SC2086
    DOCK_BAD_STEPS_AT=5 "$bin/dock-launch" $flags --out "$work/bad" >/dev/null 2>"$work/bad.err" || fail "hostile run: exit $?"
    # the physics (columns 1-15) is the fault-free run's; a malformed early answer to step 6 may
    # have been held in its period (cmd_step, column 16): holding is what the guard does with it
    cut -d, -f1-15 "$work/clean/trajectory.csv" >"$work/clean.phys"
    cut -d, -f1-15 "$work/bad/trajectory.csv" >"$work/bad.phys"
    cmp "$work/clean.phys" "$work/bad.phys" || fail "a hostile command was applied"
    no_50N_row "$work/bad" || fail "a row applied a hostile 50 N command"
    # the malformed answer to step 6 either arrives before the plant publishes step 6 (refused as
    # future; the real answer is applied) or after (it answers step 6 with a bad value, the row of
    # step 6 holds step 5's command, and the real answer is then refused as a duplicate): 7 or 8
    # refusals, and which one the recorded row of step 6 (line 8) says
    held=$(awk -F, 'NR == 8 { print ($16 == 5) ? 1 : ($16 == 6) ? 0 : "bad" }' "$work/bad/trajectory.csv")
    case "$held" in 0 | 1) ;; *) fail "row of step 6 names cmd_step '$(sed -n 8p "$work/bad/trajectory.csv" | cut -d, -f16)'" ;; esac
    # held: the real answer to step 6 is refused too, if the commander sent it (its KEEP_LAST 1
    # reader may already hold step 7 when it looks); the recorder's table says whether it did
    real6=$(/usr/bin/python3 -c 'import sys, h5py
t = h5py.File(sys.argv[1] + "/recording.h5", "r")["ActuatorCommand"][:]
print(int(any(r["step"] == 6 and r["refused"] == 0 and r["F_c_applied"] == 0.0 for r in t)))' "$work/bad") ||
      fail "cannot read the recorded ActuatorCommand table"
    want=$((7 + held * real6))
    [ "$(rejected "$work/bad")" = "$want" ] || fail "rejected_commands = $(rejected "$work/bad"), expected $want (step 6 held: $held)"
    echo "ok: 7 hostile commands refused and counted (step 6 held: $held, its real answer sent: $real6), trajectory unchanged" ;;
  steps-realtime)
    flags="--domain $domain --no-plot --time realtime --set F_c_max=100 --set T=0.5 $inject"
    # shellcheck disable=SC2086
    DOCK_BAD_STEPS_AT=200 "$bin/dock-launch" $flags --out "$work/bad" >/dev/null 2>"$work/bad.err" || fail "hostile run: exit $?"
    no_50N_row "$work/bad" || fail "a row applied a hostile 50 N command"
    n=$(rejected "$work/bad")
    [ -n "$n" ] && [ "$n" -ge 7 ] || fail "rejected_commands = '$n', expected at least 7"
    grep -q "dock-plant: DONE" "$work/bad.err" || fail "the plant did not end cleanly"
    echo "ok: the real-time plant refused $n commands, none applied, and ended cleanly" ;;
  flood)
    flags="--domain $domain --no-plot --set F_c_max=100 --set T=0.5 $inject"
    # shellcheck disable=SC2086
    env -u DOCK_BAD_FLOOD "$bin/dock-launch" $flags --out "$work/clean" >/dev/null 2>"$work/clean.err" || fail "clean run"
    # shellcheck disable=SC2086
    DOCK_BAD_FLOOD=6 "$bin/dock-launch" $flags --out "$work/bad" >/dev/null 2>"$work/bad.err" || fail "flooded run: exit $?"
    grep -q "dock-plant: flood on ActuatorCommand" "$work/bad.err" || fail "the plant did not detect the flood"
    grep -q '"INPUT_FLOOD"' "$work/bad/recording.json" || fail "no FaultReport INPUT_FLOOD reached the recorder"
    cmp "$work/clean/trajectory.csv" "$work/bad/trajectory.csv" || fail "a flooded duplicate was applied"
    echo "ok: the flood was detected, reported (FaultReport INPUT_FLOOD recorded) and its duplicates refused" ;;
  second-writer | second-writer-realtime | second-writer-lapse)
    time_flag=""
    [ "$mode" = second-writer-realtime ] && time_flag="--time realtime"
    scn="--set U=0.7" late=""
    # long enough for the lapse; the second writer answers 600 ms late, so that its first answer
    # comes after the real one's lease has lapsed (it was never refused: a take-over could happen)
    [ "$mode" = second-writer-lapse ] && scn="$scn --set settle_time=8" late="DOCK_BAD_LATE_MS=600"
    # shellcheck disable=SC2086
    "$bin/dock-sim" $scn --out "$work/sim" >/dev/null 2>"$work/sim.err" || fail "dock-sim"
    # shellcheck disable=SC2086
    "$bin/dock-launch" --domain "$domain" --no-plot $time_flag $scn --out "$work/dds" >/dev/null 2>"$work/dds.err" &
    launch=$!
    i=0
    while ! grep -q "dock-plant: RUNNING" "$work/dds.err" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
    # shellcheck disable=SC2086
    env DOCK_BAD_CONST=50 $late timeout 60 "$tbin/dock-bad-commander" --domain "$domain" --startup-timeout 20 \
      >/dev/null 2>"$work/second.err" &
    second=$!
    if [ "$mode" = second-writer-lapse ]; then
      i=0
      while ! grep -q "dock-bad-commander: RUNNING" "$work/second.err" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
      imp=$(sed -n 's/^dock-impedance \([0-9]*\)$/\1/p' "$work/dds/launch.pids")
      [ -n "$imp" ] || fail "no dock-impedance pid in launch.pids"
      kill -STOP "$imp"; sleep 1.2; kill -CONT "$imp"
      echo "stopped dock-impedance (pid $imp) for 1.2 s, its lease lapsed, with the second writer matched and silent"
    fi
    wait "$launch"; rc=$?
    kill "$second" 2>/dev/null; wait "$second" 2>/dev/null
    [ $rc -eq 0 ] || fail "dock-launch exited $rc"
    grep -q "dock-plant: a second writer of ActuatorCommand (dock-bad-commander) is refused" "$work/dds.err" ||
      fail "the second writer was not reported"
    no_50N_row "$work/dds" || fail "a row applied the second writer's 50 N"
    if [ "$mode" != second-writer-realtime ]; then
      cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || fail "a second writer's command was applied"
      echo "ok: the second writer was refused and reported; trajectory byte-identical to dock-sim"
    else
      echo "ok: the second writer was refused and reported; no row applied its 50 N (real time)"
    fi ;;
  prestart-writer | postlapse-writer | twelve-writers-lapse)
    scn="--set U=0.7" n=1 early=0
    # before the run, it also writes step 0's command as soon as it has matched the plant's reader:
    # the first writer the plant hears, for certain
    [ "$mode" = prestart-writer ] && early=1
    # lockstep waits for the stopped controller: the run cannot end during the lapse, so no longer run is needed
    # twelve join once the run is under way (started before it, their health samples, all of one
    # instance, would push the controller's RUNNING out of the plant's KEEP_LAST 8 health history
    # before its start gate reads it: a limit docs/security.md names), and the run is long enough
    # for them to match before the controller is stopped
    [ "$mode" = twelve-writers-lapse ] && n=12 scn="$scn --set settle_time=8"
    # shellcheck disable=SC2086
    "$bin/dock-sim" $scn --out "$work/sim" >/dev/null 2>"$work/sim.err" || fail "dock-sim"
    writers=""
    start_writers() { # N: split writers of 50 N (no health from their participant)
      i=0
      while [ $i -lt "$1" ]; do
        env DOCK_BAD_CONST=50 DOCK_BAD_SPLIT=1 DOCK_BAD_EARLY=$early timeout 90 "$tbin/dock-bad-commander" --domain "$domain" \
          --startup-timeout 60 >/dev/null 2>"$work/writer$i.err" &
        writers="$writers $!" i=$((i + 1))
      done
    }
    [ "$mode" = prestart-writer ] && start_writers "$n"
    [ "$mode" = prestart-writer ] && sleep 1 # matched with nothing yet: it waits for a plant
    # shellcheck disable=SC2086
    timeout 120 "$bin/dock-launch" --domain "$domain" --no-plot $scn --out "$work/dds" >/dev/null 2>"$work/dds.err" &
    launch=$!
    i=0
    while ! grep -q "dock-plant: RUNNING" "$work/dds.err" 2>/dev/null && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
    if [ "$mode" = twelve-writers-lapse ]; then
      start_writers "$n"
      i=0
      while [ "$(cat "$work"/writer*.err 2>/dev/null | grep -c 'dock-bad-commander: RUNNING')" -lt "$n" ] && [ $i -lt 300 ]; do
        sleep 0.1; i=$((i + 1))
      done
      [ $i -lt 300 ] || fail "the $n writers did not all match the plant within 30 s"
    fi
    if [ "$mode" != prestart-writer ]; then
      imp=$(sed -n 's/^dock-impedance \([0-9]*\)$/\1/p' "$work/dds/launch.pids")
      [ -n "$imp" ] || fail "no dock-impedance pid in launch.pids"
      kill -STOP "$imp"
      [ "$mode" = postlapse-writer ] && { sleep 0.3; start_writers 1; }
      sleep 1.2; kill -CONT "$imp"
      echo "stopped dock-impedance (pid $imp) for 1.2 s or more: its lease lapsed"
    fi
    wait "$launch"; rc=$?
    # shellcheck disable=SC2086
    kill $writers 2>/dev/null; wait 2>/dev/null
    [ $rc -eq 0 ] || fail "dock-launch exited $rc"
    grep -qE "dock-plant: a (second )?writer of ActuatorCommand \(dock-bad-commander\) is refused" "$work/dds.err" ||
      fail "the hostile writer was not reported"
    no_50N_row "$work/dds" || fail "a row applied a hostile writer's 50 N"
    cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || fail "a hostile writer's command was applied (trajectory differs)"
    echo "ok ($mode, $n writer(s)): never obeyed; trajectory byte-identical to dock-sim" ;;
  second-writer-copies)
    # a refused second ActuatorCommand writer answering each step with 17 copies of 50 N: the
    # plant's command reader keeps every sample (KEEP_ALL), so none pushes the real answer out
    scn="--set U=0.7"
    # shellcheck disable=SC2086
    "$bin/dock-sim" $scn --out "$work/sim" >/dev/null 2>"$work/sim.err" || fail "dock-sim"
    # shellcheck disable=SC2086
    timeout 100 "$bin/dock-launch" --domain "$domain" --no-plot $scn --out "$work/dds" >/dev/null 2>"$work/dds.err" &
    launch=$!
    i=0
    while ! grep -q "dock-plant: RUNNING" "$work/dds.err" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
    env DOCK_BAD_CONST=50 DOCK_BAD_FLOOD=16 timeout 60 "$tbin/dock-bad-commander" --domain "$domain" --startup-timeout 20 \
      >/dev/null 2>"$work/second.err" &
    second=$!
    wait "$launch"; rc=$?
    kill "$second" 2>/dev/null; wait "$second" 2>/dev/null
    [ $rc -eq 0 ] || fail "dock-launch exited $rc beside 17 copies a step from a refused writer"
    grep -q "dock-plant: a second writer of ActuatorCommand (dock-bad-commander) is refused" "$work/dds.err" ||
      fail "the second writer was not reported"
    cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || fail "trajectory differs from dock-sim"
    echo "ok: 17 copies a step from a refused writer: trajectory byte-identical to dock-sim" ;;
  forged-status | forged-status-guided)
    # a second LatchStatus writer forges run_complete LATCHED_FIRST_IMPACT from step 300, before
    # any contact: the plant, the recorder and the GNC obey the proven monitor only, and the run
    # goes to dock-sim's end (guided: the GNC's thrust follows the status, so a forgery it took
    # would change the trajectory)
    scn="--set U=0.7"
    [ "$mode" = forged-status-guided ] && scn="--set approach=guided"
    # shellcheck disable=SC2086
    "$bin/dock-sim" $scn --out "$work/sim" >/dev/null 2>"$work/sim.err" || fail "dock-sim"
    v_sim=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$work/sim/summary.json" | head -1)
    timeout 60 "$tbin/dock-forged-status" --domain "$domain" --from-step 300 --startup-timeout 40 >/dev/null 2>"$work/forger.err" &
    forger=$!
    # shellcheck disable=SC2086
    timeout 100 "$bin/dock-launch" --domain "$domain" --no-plot $scn --out "$work/dds" >/dev/null 2>"$work/dds.err"
    rc=$?
    wait "$forger"; frc=$?
    [ $frc -eq 0 ] || fail "the forger wrote nothing (exit $frc)"
    [ $rc -eq 0 ] || fail "dock-launch exited $rc"
    grep -q "dock-plant: a second writer of LatchStatus (dock-forged-status) is refused" "$work/dds.err" ||
      fail "the forged status writer was not refused"
    cmp "$work/sim/trajectory.csv" "$work/dds/trajectory.csv" || fail "the forged status changed the run (trajectory differs from dock-sim)"
    # the recorder keeps the proven monitor's statuses only: one writer in recording.h5's table
    nw=$(/usr/bin/python3 -c 'import sys, h5py
t = h5py.File(sys.argv[1] + "/recording.h5", "r")["LatchStatus"][:]
print(len(set(bytes(r["writer_guid"]) for r in t)))' "$work/dds") || fail "cannot read the recorded LatchStatus table"
    [ "$nw" = 1 ] || fail "recording.h5 holds LatchStatus of $nw writers: the forger's statuses were recorded as the run's"
    v_rec=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$work/dds/summary.json" | head -1)
    [ "$v_rec" = "$v_sim" ] || fail "the recorded verdict is $v_rec, dock-sim's $v_sim"
    echo "ok: the forged run_complete was refused; trajectory byte-identical to dock-sim, verdict $v_rec" ;;
  *) echo "hostile_commands.sh: unknown mode $mode"; exit 2 ;;
esac
exit 0
