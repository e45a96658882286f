#!/bin/sh
# A controller whose ActuatorCommand writer is in a participant that publishes no ComponentHealth
# (dock-bad-commander, DOCK_BAD_SPLIT=1): the recorder cannot know that this writer has matched
# its VOLATILE reader (docs/roles.md, "Health from the writer's participant"), so it waits the
# warning time (2 s with a 4 s start-up timeout) before it starts, and names the writer. The run
# ends without a verdict (the plant refuses that health: it is not from the participant in the
# impedance role). Judged from the log lines, in their order, the recorder's health states as
# dock-echo receives them (WAITING to RUNNING: at least the 2 s wait), and the run's files.
# Usage: split_commander.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; tail -n 30 "$work/dds.err"; exit 1; }
# the recorder's health states as they arrive on the bus, stamped by a reader outside it
"$bin/dock-echo" --domain "$domain" --duration 40 ComponentHealth >"$work/echo.jsonl" 2>"$work/echo.err" &
echo_pid=$!
i=0
while ! grep -q "read-only" "$work/echo.err" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
DOCK_BAD_SPLIT=1 timeout 60 "$bin/dock-launch" --domain "$domain" --no-plot --set T=0.5 --startup-timeout 4 \
  --replace "dock-impedance=$tbin/dock-bad-commander" --out "$work/dds" >/dev/null 2>"$work/dds.err"
rc=$?
[ $rc -ne 0 ] || fail "dock-launch exited 0: the plant obeyed a controller whose health is not from its role"
[ $rc -ne 124 ] || fail "dock-launch did not end within 60 s"
# exactly 1 (a component failed, common/dock_exit.h): not a crash, nor a sanitizer's 86
[ $rc -eq 1 ] || fail "dock-launch exited $rc, expected 1"
w=$(grep -n "dock-recorder: warning: after 2 s dock-bad-commander, the writer of ActuatorCommand, has sent no ComponentHealth here: starting without" \
  "$work/dds.err" | head -n 1 | cut -d: -f1)
[ -n "$w" ] || fail "the recorder did not name the writer it never heard from"
r=$(grep -n "dock-recorder: RUNNING" "$work/dds.err" | head -n 1 | cut -d: -f1)
[ -z "$r" ] || [ "$r" -gt "$w" ] || fail "the recorder reported RUNNING (line $r) before it gave up waiting (line $w)"
kill "$echo_pid" 2>/dev/null; wait "$echo_pid" 2>/dev/null
# WAITING comes before the start gate, RUNNING after it: at least the 2 s of the wait between them
held=$(/usr/bin/python3 - "$work/echo.jsonl" <<'PY'
import json, sys
rx = {}
for line in open(sys.argv[1]):
    try:
        j = json.loads(line)
    except ValueError:
        continue
    if j.get("writer") == "dock-recorder" and j.get("valid"):
        rx.setdefault(j["sample"]["state"], j["rx_ns"])
print("%.3f" % ((rx[2] - rx[1]) * 1e-9) if 1 in rx and 2 in rx else "none")
PY
)
[ "$held" != none ] || fail "dock-echo saw no WAITING and RUNNING of the recorder"
/usr/bin/python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) >= 1.9 else 1)' "$held" ||
  fail "the recorder's RUNNING arrived $held s after its WAITING, expected at least the 2 s wait"
rows=$(($(cat "$work/dds/trajectory.csv" 2>/dev/null | wc -l) - 1))
[ "$rows" -le 0 ] || fail "trajectory.csv has $rows rows: the run started"
echo "ok: the recorder waited for the writer it never heard from ($held s from WAITING to RUNNING on the bus), named it, and only then started (dock-launch exit $rc)"
