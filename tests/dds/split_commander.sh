#!/bin/sh
# A controller whose ActuatorCommand writer is in a participant that publishes no ComponentHealth
# (dock-bad-commander, DOCK_BAD_SPLIT=1): the recorder cannot know that this writer has matched
# its VOLATILE reader (docs/roles.md, "Health from the writer's participant"), so it does not start
# and says why; the run ends without a verdict (the plant refuses that health as well: it is not
# from the participant in the impedance role). Judged from the log lines and the run's files.
# Usage: split_commander.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; tail -n 30 "$work/dds.err"; exit 1; }
DOCK_BAD_SPLIT=1 timeout 60 "$bin/dock-launch" --domain "$domain" --no-plot --set T=0.5 --startup-timeout 4 \
  --replace "dock-impedance=$tbin/dock-bad-commander" --out "$work/dds" >/dev/null 2>"$work/dds.err"
rc=$?
[ $rc -ne 0 ] || fail "dock-launch exited 0: the recorder started without hearing from the commands' writer"
[ $rc -ne 124 ] || fail "dock-launch did not end within 60 s"
grep -q "dock-recorder: warning: after 2 s dock-bad-commander, the writer of ActuatorCommand, has sent no ComponentHealth here" "$work/dds.err" ||
  fail "the recorder did not name the writer it never heard from"
! grep -q "dock-recorder: RUNNING" "$work/dds.err" || fail "the recorder reported RUNNING"
[ ! -e "$work/dds/trajectory.csv" ] || fail "a trajectory was written: the run started"
echo "ok: the recorder refused to start (dock-launch exit $rc) and named the unheard writer"
