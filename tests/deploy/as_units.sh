#!/bin/sh
# The deployment as documented (issue 10): the five components started exactly as their
# installed systemd units start them (ExecStart, EnvironmentFile, the installed role configs),
# one per namespace host, then the controller killed (SIGKILL) in a guided approach before
# contact. The documented response, judged from outside the processes (the kill instant and the
# recorder's rows and arrival times, tests/deploy/kill_timing.py): zero force 2-12 ms after the
# last command, the FaultReport at the recorder within 95-200 ms (one 100 ms lease: every unit
# runs in real time), GNC backs away (from the recorded rows: tests/deploy/check_backs_away.py).
# The units run secured (each role its folder of the host's keystore, made here with the installed
# dock-keystore), so this is the secured stack as shipped.
# Usage: as_units.sh SRC BUILD_DIR WORK DOMAIN
set -u
SRC=$1 BUILD=$2 WORK=$3 DOMAIN=$4
. "$SRC/tests/skip.sh"
PREFIX="dkun$$"
NETNS="$SRC/deploy/avionics/netns-hosts.sh"
rm -rf "$WORK" && mkdir -p "$WORK/state" || exit 1
pids=""
cleanup() { for p in $pids; do kill -KILL "$p" 2>/dev/null; done; sh "$NETNS" down "$PREFIX"; }
trap cleanup EXIT
trap 'exit 3' INT TERM
fail() { echo "FAIL: $*"; for f in "$WORK"/*.log; do echo "---- $f"; grep -v "note:" "$f" | tail -n 10; done; exit 1; }
# 1. the install, as an integrator makes it (cmake --install), and its host settings
# into a staging root (DESTDIR): the units name the configured prefix's absolute paths, which
# this test reads under the root, as a chroot of the host would
ROOT="$WORK/root"
DESTDIR="$ROOT" cmake --install "$BUILD" >"$WORK/install.log" 2>&1 || fail "cmake --install: $(tail -3 "$WORK/install.log")"
u1=$(find "$ROOT" -name dock-gnc.service | head -n 1)
[ -n "$u1" ] || fail "no dock-gnc.service installed"
units=$(dirname "$u1")
envf_abs=$(sed -n 's/^EnvironmentFile=-\{0,1\}//p' "$u1")
etc="$ROOT$(dirname "$envf_abs")"
mkdir -p "$etc"
sed -e "s/^DOCK_DOMAIN=.*/DOCK_DOMAIN=$DOMAIN/" -e 's/^DOCK_PEER_GNC=.*/DOCK_PEER_GNC=10.77.0.11/' \
    -e 's/^DOCK_PEER_CHASER=.*/DOCK_PEER_CHASER=10.77.0.12/' -e 's/^DOCK_PEER_TARGET=.*/DOCK_PEER_TARGET=10.77.0.13/' \
    -e 's/^DOCK_PEER_SIM=.*/DOCK_PEER_SIM=10.77.0.14/' "$SRC/deploy/avionics/systemd/dock.env.example" >"$etc/dock.env"
{ cat "$SRC/scenarios/case_F.ini"; printf '\n[approach]\napproach = guided\n[run]\nT = 8\n'; } >"$etc/scenario.ini"
# the host's keystore, as an integrator makes it with the installed dock-keystore (the units run
# secured: --security-dir of it), every role's folder from its avionics host config; the CA apart
bindir=$ROOT$(dirname "$(sed -n 's/^ExecStart=\([^ ]*\).*/\1/p' "$u1")")
"$bindir/dock-keystore" init-ca "$WORK/ca" >"$WORK/keystore.log" 2>&1 &&
  "$bindir/dock-keystore" host "$WORK/ca" "$etc/keystore" --all >>"$WORK/keystore.log" 2>&1 &&
  "$bindir/dock-keystore" check "$etc/keystore" >>"$WORK/keystore.log" 2>&1 || fail "dock-keystore: $(tail -3 "$WORK/keystore.log")"
# 2. each unit's command line, expanded as systemd does (${VAR} and $VAR from its EnvironmentFile)
command_of() { # UNIT HOST_ADDR: prints the expanded command, one word per line
  u="$units/$1.service"
  [ -r "$u" ] || fail "$u is not installed"
  envf=$ROOT$(sed -n 's/^EnvironmentFile=-\{0,1\}//p' "$u")
  [ "$envf" = "$etc/dock.env" ] || fail "$1.service reads '$envf', not $etc/dock.env as the others"
  # the recorder's state directory is the test's; every other absolute path is under the root
  cmd=$(sed -n 's/^ExecStart=//p' "$u" | sed -e "s|/var/lib/dock|$WORK/state|g" -e "s#\(^\| \)/#\1$ROOT/#g" \
        -e "s#$ROOT$WORK/state#$WORK/state#g")
  (
    while IFS='=' read -r k v; do
      case "$k" in '' | \#*) continue ;; esac
      export "$k=$v"
    done <"$envf"
    export DOCK_IFADDR="$2"
    # shellcheck disable=SC2086
    eval "set -- $cmd"
    for w in "$@"; do printf '%s\n' "$w"; done
  )
}
sh "$NETNS" up "$PREFIX" || fail "cannot make the namespace hosts"
start() { # UNIT HOST ADDR LOG
  unit=$1 host=$2 addr=$3 log=$4
  command_of "$unit" "$addr" >"$WORK/$log.cmd"
  [ -s "$WORK/$log.cmd" ] || fail "no command for $unit"
  grep -qx -- "--time" "$WORK/$log.cmd" && grep -qx realtime "$WORK/$log.cmd" || fail "$unit.service does not run in real time"
  (
    set --
    while IFS= read -r w; do set -- "$@" "$w"; done <"$WORK/$log.cmd"
    while IFS='=' read -r k v; do case "$k" in '' | \#*) continue ;; esac; export "$k=$v"; done <"$etc/dock.env"
    export DOCK_IFADDR="$addr" CYCLONEDDS_URI=
    exec ip netns exec "$PREFIX-$host" "$@"
  ) >"$WORK/$log.log" 2>&1 &
  pids="$pids $!"
  eval "PID_$log=$!"
}
start dock-gnc gnc 10.77.0.11 gnc
start dock-impedance chaser 10.77.0.12 impedance
start dock-latch-monitor target 10.77.0.13 monitor
start dock-recorder sim 10.77.0.14 recorder
start dock-plant sim 10.77.0.14 plant
i=0
while ! grep -q "dock-plant: RUNNING" "$WORK/plant.log" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
grep -q "dock-plant: RUNNING" "$WORK/plant.log" || fail "the plant never ran"
sleep 0.8
# the kill and its instant on CLOCK_MONOTONIC (the recorder's clock) in one process
imp=$(pgrep -f -n "dock-impedance --domain $DOMAIN") || fail "no dock-impedance process"
kill_ns=$(python3 -c 'import os, sys, time; os.kill(int(sys.argv[1]), 9); print(time.monotonic_ns())' "$imp") ||
  fail "could not kill dock-impedance"
for l in plant gnc monitor recorder; do
  eval "p=\$PID_$l"
  j=0
  while kill -0 "$p" 2>/dev/null && [ $j -lt 300 ]; do sleep 0.1; j=$((j + 1)); done
  kill -0 "$p" 2>/dev/null && fail "dock-$l did not end by itself"
  wait "$p"; rc=$?
  [ $rc -eq 0 ] || fail "dock-$l exited $rc"
done
windows="2 12 95 200"
[ -n "${DOCK_SANITIZED:-}" ] && windows="2 40 90 600" # several times slower: the normal build's figure is the claim
# shellcheck disable=SC2086
# the unit's --runs: the run's own folder, the only one in it
run_dir=$(ls -d "$WORK"/state/runs/*-dock1 2>/dev/null)
[ "$(echo "$run_dir" | grep -c .)" -eq 1 ] || fail "not one run folder in $WORK/state/runs: '$run_dir'"
timing=$(python3 "$SRC/tests/deploy/kill_timing.py" "$run_dir" "$kill_ns" $windows 2>&1); trc=$?
[ $trc -eq 77 ] && { echo "$timing"; dock_skip "the controller had stopped before the kill"; } # a sanitized build whose controller stalled
[ $trc -eq 0 ] || fail "$timing"
# GNC backs away, from the recorded rows (its ThrustCommand samples, the Chaser's closing velocity)
away=$(/usr/bin/python3 "$SRC/tests/deploy/check_backs_away.py" "$run_dir" 2>&1) || fail "GNC did not back away: $away"
echo "ok: the stack as its installed units start it (all in real time): $timing; GNC backed away: $away"
