#!/bin/sh
# A node's writers stay alive through its start gate (the framework asserts their liveliness
# while it waits): an outside reader of ActuatorCommand (dock-live-probe, the QoS table's
# MANUAL_BY_TOPIC lease) sees no lapse of the controller's writer before its first command.
# dock-gnc starts 1 s late (a wrapper in its role), so the controller waits for the scenario
# with its writer matched for well over the 100 ms lease (as when a conformance candidate
# starts first). Without the assertion the latch monitor may report COMMAND_LOST at step 0.
# Usage: start_liveliness.sh BIN_DIR TEST_BIN_DIR WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
printf '#!/bin/sh\nsleep 1\nexec "%s/dock-gnc" "$@"\n' "$bin" >"$work/late-gnc" && chmod +x "$work/late-gnc" || exit 1
"$tbin/dock-live-probe" --domain "$domain" --startup-timeout 60 >"$work/probe.txt" 2>"$work/probe.err" &
probe=$!
"$bin/dock-launch" --domain "$domain" --no-plot --time realtime --replace dock-gnc="$work/late-gnc" --out "$work/run" \
  >"$work/run.txt" 2>"$work/run.err"
rc=$?
wait $probe
prc=$?
cat "$work/probe.txt"
[ $rc -eq 0 ] || { echo "FAIL: dock-launch exited $rc"; tail -20 "$work/run.err"; exit 1; }
[ $prc -eq 0 ] || { echo "FAIL: dock-live-probe exited $prc"; cat "$work/probe.err"; exit 1; }
n=$(sed -n 's/^live-probe: lapses_before_first_command \([0-9]*\),.*/\1/p' "$work/probe.txt")
[ "$n" = 0 ] || { echo "FAIL: the controller's ActuatorCommand writer lapsed ${n:-?} times before its first command"; exit 1; }
if grep -q "COMMAND_LOST" "$work/run.err"; then echo "FAIL: COMMAND_LOST in a fault-free run"; grep COMMAND_LOST "$work/run.err"; exit 1; fi
echo "no lapse before the first command"
