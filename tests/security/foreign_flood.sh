#!/bin/sh
# Issue 28, item 1: samples of other dockings written in the run's partition, before and during a
# secured run, by the least-privileged identity (the recorder's). Cyclone 0.10.2 retried each one
# a reader's 128-instance limit rejected, in its receive thread, for as long as the writer lived:
# every process froze. Now the docking filter leaves them out before the readers' histories.
# Judged from outside the stack: lockstep byte-identical to dock-sim; the flood reported by the
# plant as a recorded FaultReport INPUT_FLOOD naming other dockings (of the start's flood or the
# later one: the topic keeps the newest report of a kind); in real time the verdict and
# contacts are dock-sim's; the flooder wrote every batch (it exits 0 only then).
# Usage: foreign_flood.sh BIN TBIN PKI WORK DOMAIN [SAMPLES]
set -u
BIN=$1 TBIN=$2 PKI=$3 WORK=$4 DOMAIN=$5 SAMPLES=${6:-300}
PY=/usr/bin/python3
fail() { echo "FAIL: $*"; for f in "$WORK"/*.err; do echo "== $f"; tail -n 15 "$f"; done; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
"$BIN/dock-sim" --out "$WORK/sim" >/dev/null 2>&1 || fail "dock-sim"

# flooded MODE: a secured run of MODE beside a flooder; its folder is $WORK/MODE
flooded() {
  mode=$1
  timeout 200 "$TBIN/dock-foreign-flood" --security-dir "$PKI" --domain "$DOMAIN" --samples "$SAMPLES" --when both \
    --after 0.5 --hold 150 --startup-timeout 60 2>"$WORK/flood-$mode.err" &
  flood=$!
  timeout 150 "$BIN/dock-launch" --security-dir "$PKI" --domain "$DOMAIN" --no-plot --time "$mode" \
    --out "$WORK/$mode" >/dev/null 2>"$WORK/launch-$mode.err"
  rc=$?
  kill -TERM "$flood" 2>/dev/null
  wait "$flood"
  frc=$?
  [ $rc -eq 0 ] || fail "$mode: dock-launch exited $rc beside the flood"
  [ $frc -eq 0 ] || fail "$mode: the flooder did not write and hold both batches (exit $frc)"
  [ "$(grep -c "wrote $SAMPLES ComponentHealth samples of other dockings" "$WORK/flood-$mode.err")" -eq 2 ] ||
    fail "$mode: the flooder wrote fewer than two batches"
  # the plant's own FaultReport, as the recorder received it
  "$PY" - "$WORK/$mode/recording.h5" "$SAMPLES" <<'PYEOF' || fail "$mode: no INPUT_FLOOD naming other dockings recorded"
import sys, h5py
rows = h5py.File(sys.argv[1], "r")["FaultReport"][:]
floods = [r for r in rows if r["kind"] == 4 and r["reporter"] == 0 and b"of other dockings" in r["detail"]]
# FaultReport keeps the newest report of each kind (KEEP_LAST 1): a recorder that lags (a
# sanitized build) may receive only the newer of the two floods' reports, so one is asked for
if not floods:
    sys.exit("no flood of other dockings recorded; FaultReport rows: %r" % [(int(r["step"]), bytes(r["detail"])) for r in rows])
for r in floods:
    print("recorded at step %d:" % r["step"], r["detail"].decode())
PYEOF
}

flooded lockstep
cmp "$WORK/sim/trajectory.csv" "$WORK/lockstep/trajectory.csv" || fail "lockstep: trajectory differs from dock-sim"
flooded realtime
"$PY" - "$WORK/sim/summary.json" "$WORK/realtime/summary.json" <<'PYEOF' || fail "realtime: the verdict changed"
import json, sys
sim, rt = (json.load(open(f)) for f in sys.argv[1:3])
for k in ("verdict", "contacts", "contacts_before_latch"):
    if sim[k] != rt[k]:
        sys.exit("%s: dock-sim %r, real time %r" % (k, sim[k], rt[k]))
if abs(sim["t_latch"] - rt["t_latch"]) > 0.1:
    sys.exit("t_latch: dock-sim %.4f s, real time %.4f s" % (sim["t_latch"], rt["t_latch"]))
PYEOF
echo "ok: $SAMPLES + $SAMPLES samples of other dockings: lockstep byte-identical, real-time verdict dock-sim's, flood recorded"
