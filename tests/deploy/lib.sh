# Helpers of the deployment and fault tests (sourced). Every process a test starts is
# recorded and killed on every exit path; every wait is bounded.
#   BIN   build/bin          WORK  the test's own directory       DOMAIN  its own DDS domain
# The loopback tests run in a network namespace of their own (unshare -n, only lo).

PIDS=""
NAMES=""

die() { echo "FAIL: $*"; dump_logs; exit 1; }

dump_logs() {
  for f in "$WORK"/*.log; do
    [ -f "$f" ] || continue
    echo "---- $f"; tail -n 25 "$f"
  done
}

# start NAME LOGNAME CMD...: run CMD in the background, stdout+stderr to WORK/LOGNAME.log
start() {
  _n=$1; _l=$2; shift 2
  "$@" >"$WORK/$_l.log" 2>&1 &
  _p=$!
  PIDS="$PIDS $_p"
  NAMES="$NAMES $_l:$_p"
  eval "PID_$(echo "$_l" | tr -c 'a-zA-Z0-9\n' _)=$_p"
}

pid_of() { eval "echo \${PID_$(echo "$1" | tr -c 'a-zA-Z0-9\n' _)}"; }

stop_all() {
  for p in $PIDS; do kill -TERM "$p" 2>/dev/null; done
  _i=0
  while [ $_i -lt 30 ]; do
    _alive=0
    for p in $PIDS; do kill -0 "$p" 2>/dev/null && _alive=1; done
    [ $_alive -eq 0 ] && break
    sleep 0.1; _i=$((_i + 1))
  done
  for p in $PIDS; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
  PIDS=""
}

# wait_log LOGNAME REGEX SECONDS: until the log matches (0) or the time is up (1)
wait_log() {
  _i=0; _lim=$(($3 * 10))
  while [ $_i -lt $_lim ]; do
    grep -Eq "$2" "$WORK/$1.log" 2>/dev/null && return 0
    sleep 0.1; _i=$((_i + 1))
  done
  return 1
}

# wait_exit PID SECONDS: wait for it to end; its status in WAIT_RC (124 if it did not end)
wait_exit() {
  _i=0; _lim=$(($2 * 10))
  while kill -0 "$1" 2>/dev/null && [ $_i -lt $_lim ]; do sleep 0.1; _i=$((_i + 1)); done
  if kill -0 "$1" 2>/dev/null; then WAIT_RC=124; return 1; fi
  wait "$1"; WAIT_RC=$?
  return 0
}

# The five components on loopback with the avionics role configs (deploy/avionics/), every
# address 127.0.0.1: what runs on the hosts, with its 1 s participant lease.
# COMMON: flags every node gets; GNC_FLAGS: the scenario; PLANT_FLAGS: the plant's own.
export DOCK_IFADDR=127.0.0.1 DOCK_PEER_GNC=127.0.0.1 DOCK_PEER_CHASER=127.0.0.1 DOCK_PEER_TARGET=127.0.0.1 \
       DOCK_PEER_SIM=127.0.0.1 CYCLONEDDS_URI=
role_cfg() { echo "$SRC/deploy/avionics/cyclonedds-$1.xml"; }
start_monitor() { # LOGNAME
  start mon "$1" "$BIN/dock-latch-monitor" --domain "$DOMAIN" --dds-config "$(role_cfg target)" $COMMON
}
start_stack_loopback() {
  start gnc gnc "$BIN/dock-gnc" --domain "$DOMAIN" --dds-config "$(role_cfg gnc)" $COMMON $GNC_FLAGS
  start imp impedance "$BIN/dock-impedance" --domain "$DOMAIN" --dds-config "$(role_cfg chaser)" $COMMON
  start_monitor monitor
  # REC_RUNS set: the recorder makes the run's own folder in it (--runs), else it writes WORK/out
  if [ -n "${REC_RUNS:-}" ]; then
    start rec recorder "$BIN/dock-recorder" --domain "$DOMAIN" --dds-config "$(role_cfg sim)" $COMMON --runs "$REC_RUNS"
  else
    start rec recorder "$BIN/dock-recorder" --domain "$DOMAIN" --dds-config "$(role_cfg sim)" $COMMON --out "$WORK/out"
  fi
  start plant plant "$BIN/dock-plant" --domain "$DOMAIN" --dds-config "$(role_cfg sim)" $COMMON $PLANT_FLAGS
}

# num LOGNAME REGEX-WITH-ONE-NUMBER-GROUP (sed -E): the first number captured
num() { sed -nE "s/.*$2.*/\1/p" "$WORK/$1.log" | head -n 1; }
