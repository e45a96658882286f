#!/bin/sh
# dock-echo (issue 12, item 3) on a lockstep dock-launch run of case F, judged against the
# recorder's recording.h5 of the same run (tests/dds/check_echo.py): every echoed sample is the
# recorded one, field for field and stamp for stamp; a jq pipeline reads the lines; another
# docking's echo prints nothing; SIGTERM ends it with 3; a bad topic or none is refused with 2.
# Usage: echo.sh BIN_DIR SRC_DIR WORK DOMAIN
set -u
bin=$1 src=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do echo "---- $f"; tail -n 5 "$f"; done; exit 1; }
"$bin/dock-echo" NoSuchTopic >/dev/null 2>"$work/bad.err"; rc=$?
[ $rc -eq 2 ] && grep -q "'NoSuchTopic' is no topic" "$work/bad.err" || fail "an unknown topic: exit $rc, $(cat "$work/bad.err")"
"$bin/dock-echo" --domain "$domain" >/dev/null 2>"$work/none.err"; rc=$?
[ $rc -eq 2 ] || fail "no topic: exit $rc"
# CYCLONEDDS_URI empty (the test's environment): the built-in loopback-only config
"$bin/dock-echo" --domain "$domain" --duration 120 all >"$work/echo.jsonl" 2>"$work/echo.err" &
e1=$!
"$bin/dock-echo" --domain "$domain" --docking-id 2 --duration 120 ProbeSensor ActuatorCommand >"$work/other.jsonl" 2>"$work/other.err" &
e2=$!
for _ in $(seq 100); do
  grep -q "read-only" "$work/echo.err" && grep -q "read-only" "$work/other.err" && break
  sleep 0.1
done
"$bin/dock-launch" --domain "$domain" --no-plot --out "$work/run" >"$work/launch.out" 2>"$work/launch.err" ||
  fail "dock-launch exited $?"
sleep 1 # the last samples and the instances' ends
kill -TERM "$e1" "$e2"
wait "$e1"; r1=$?
wait "$e2"; r2=$?
[ $r1 -eq 3 ] && [ $r2 -eq 3 ] || fail "dock-echo stopped by SIGTERM exited $r1 and $r2, expected 3"
[ -s "$work/other.jsonl" ] && fail "the echo of docking 2 printed $(wc -l <"$work/other.jsonl") lines of docking 1"
rows=$(($(wc -l <"$work/run/trajectory.csv") - 1))
n_jq=$(jq -c 'select(.topic == "PlantTruth" and .valid) | .sample.step' "$work/echo.jsonl" | wc -l) || fail "jq cannot read the lines"
[ "$n_jq" -eq "$rows" ] || fail "jq counts $n_jq PlantTruth samples, trajectory.csv has $rows rows"
/usr/bin/python3 "$src/tests/dds/check_echo.py" "$work/echo.jsonl" "$work/run" || fail "the echo differs from the recording"
echo "ok: dock-echo printed the run's samples as the recorder recorded them; jq reads them ($n_jq PlantTruth); docking 2 saw none"
