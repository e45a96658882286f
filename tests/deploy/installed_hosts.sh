# The stack as its installed systemd units start it (sourced by as_units.sh, units_stall.sh):
# installed into a staging root (DESTDIR, as an integrator's cmake --install), the host settings
# (dock.env from dock.env.example) and the host's keystore made with the installed dock-keystore,
# then each unit's ExecStart= expanded as systemd does (${VAR} and $VAR from its EnvironmentFile)
# and run on its namespace host (deploy/avionics/netns-hosts.sh), secured as shipped.
# Set before sourcing: SRC BUILD WORK DOMAIN; optional SCENARIO_T (the run's length in the
# installed scenario.ini, case F, guided: 8 s by default). Defines fail, units_up, start_unit, pids,
# and for the tests under the unit runner: start_units_run, wait_plant_running, wait_runners.
#   start_unit UNIT HOST ADDR LOG [RUNNER_SECONDS]: the unit's command on HOST, its output in
#   WORK/LOG.log, its pid in PID_LOG; with RUNNER_SECONDS, under tests/deploy/unit_runner.py (the
#   unit's own Type=, WatchdogSec=, Restart= and start limits, events in WORK/LOG.events)
. "$SRC/tests/skip.sh"
PREFIX="dkun$$"
NETNS="$SRC/deploy/avionics/netns-hosts.sh"
rm -rf "$WORK" && mkdir -p "$WORK/state" || exit 1
pids=""
cleanup() {
  for p in $pids; do kill -TERM "$p" 2>/dev/null; done
  sleep 0.3
  for p in $pids; do kill -KILL "$p" 2>/dev/null; done
  pkill -KILL -f -- "--domain $DOMAIN " 2>/dev/null
  sh "$NETNS" down "$PREFIX"
}
trap cleanup EXIT
trap 'exit 3' INT TERM
fail() { echo "FAIL: $*"; for f in "$WORK"/*.log; do echo "---- $f"; grep -v "note:" "$f" | tail -n 10; done; exit 1; }

# 1. the install and its host settings: the units name the configured prefix's absolute paths,
# which this test reads under the root, as a chroot of the host would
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
{ cat "$SRC/scenarios/case_F.ini"; printf '\n[approach]\napproach = guided\n[run]\nT = %s\n' "${SCENARIO_T:-8}"; } >"$etc/scenario.ini"
# the host's keystore (the units run secured: --security-dir of it), every role's folder from its
# avionics host config; the CA apart
bindir=$ROOT$(dirname "$(sed -n 's/^ExecStart=\([^ ]*\).*/\1/p' "$u1")")
"$bindir/dock-keystore" init-ca "$WORK/ca" >"$WORK/keystore.log" 2>&1 &&
  "$bindir/dock-keystore" host "$WORK/ca" "$etc/keystore" --all >>"$WORK/keystore.log" 2>&1 &&
  "$bindir/dock-keystore" check "$etc/keystore" >>"$WORK/keystore.log" 2>&1 || fail "dock-keystore: $(tail -3 "$WORK/keystore.log")"

# 2. each unit's command line, expanded as systemd does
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
units_up() { sh "$NETNS" up "$PREFIX" || fail "cannot make the namespace hosts"; }
start_unit() { # UNIT HOST ADDR LOG [RUNNER_SECONDS]
  unit=$1 host=$2 addr=$3 log=$4 runner=${5:-}
  command_of "$unit" "$addr" >"$WORK/$log.cmd"
  [ -s "$WORK/$log.cmd" ] || fail "no command for $unit"
  grep -qx -- "--time" "$WORK/$log.cmd" && grep -qx realtime "$WORK/$log.cmd" || fail "$unit.service does not run in real time"
  (
    set --
    [ -n "$runner" ] && set -- python3 "$SRC/tests/deploy/unit_runner.py" "$units/$unit.service" "$WORK/$log.log" \
      "$WORK/$log.events" --for "$runner" --
    while IFS= read -r w; do set -- "$@" "$w"; done <"$WORK/$log.cmd"
    while IFS='=' read -r k v; do case "$k" in '' | \#*) continue ;; esac; export "$k=$v"; done <"$etc/dock.env"
    export DOCK_IFADDR="$addr" CYCLONEDDS_URI=
    if [ -n "$runner" ]; then exec ip netns exec "$PREFIX-$host" "$@" >"$WORK/$log.runner" 2>&1; fi
    exec ip netns exec "$PREFIX-$host" "$@" >"$WORK/$log.log" 2>&1
  ) &
  pids="$pids $!"
  eval "PID_$log=$!"
}

# Under the unit runner for RUN_FOR s each (tests/deploy/unit_runner.py): the four other hosts'
# units (start_units_run rest), the SIM host's (sim), or all five (all).
start_units_run() { # all | sim | rest
  if [ "$1" != sim ]; then
    start_unit dock-gnc gnc 10.77.0.11 gnc "$RUN_FOR"
    start_unit dock-impedance chaser 10.77.0.12 impedance "$RUN_FOR"
    start_unit dock-latch-monitor target 10.77.0.13 monitor "$RUN_FOR"
  fi
  if [ "$1" != rest ]; then
    start_unit dock-recorder sim 10.77.0.14 recorder "$RUN_FOR"
    start_unit dock-plant sim 10.77.0.14 plant "$RUN_FOR"
  fi
}
wait_plant_running() {
  i=0
  while ! grep -q "dock-plant: RUNNING" "$WORK/plant.log" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
  grep -q "dock-plant: RUNNING" "$WORK/plant.log" || fail "the plant never ran"
}
# until every runner has ended (the unit ended for good or the runner's bound came)
wait_runners() {
  for l in plant gnc impedance monitor recorder; do
    eval "p=\$PID_$l"
    j=0
    while kill -0 "$p" 2>/dev/null && [ $j -lt $((RUN_FOR * 10 + 50)) ]; do sleep 0.1; j=$((j + 1)); done
    kill -0 "$p" 2>/dev/null && fail "the runner of dock-$l did not end"
  done
  run_dir=$(ls -d "$WORK"/state/runs/*-dock1 2>/dev/null)
}
