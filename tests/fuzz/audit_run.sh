#!/bin/sh
# The sample checks refuse nothing that a correct stack sends: dock-sample-audit checks every
# sample of a real dock-launch run (loopback) with dds/dock_convert.h's checks.
# Usage: audit_run.sh BIN_DIR TEST_BIN_DIR SRC_DIR WORK DOMAIN [SCENARIO_FLAG]...
set -u
bin=$1 tbin=$2 src=$3 work=$4 domain=$5
shift 5
cfg="$src/deploy/cyclonedds-loopback.xml"
rm -rf "$work" && mkdir -p "$work" || exit 1
"$tbin/dock-sample-audit" --dds-config "$cfg" --domain "$domain" --duration 60 >"$work/audit.out" 2>"$work/audit.err" &
audit=$!
trap 'kill $audit 2>/dev/null; wait $audit 2>/dev/null' EXIT
sleep 1
"$bin/dock-launch" --domain "$domain" --no-plot --timeout 60 --dds-config "$cfg" "$@" --out "$work/run" \
  >"$work/run.txt" 2>"$work/run.err" || { echo "FAIL: dock-launch failed"; tail -20 "$work/run.err"; exit 1; }
wait $audit
rc=$?
trap - EXIT
cat "$work/audit.out"
[ $rc -eq 0 ] || { echo "FAIL: the audit refused samples of a correct run (or missed its end):"; cat "$work/audit.err"; exit 1; }
for t in ProbeSensor LatchSensor ActuatorCommand PlantTruth LatchStatus ApproachPlan ScenarioParams; do
  grep -qE "^$t accepted=[1-9][0-9]* refused=0$" "$work/audit.out" || { echo "FAIL: no $t sample audited"; exit 1; }
done
echo "ok: every sample of the run passed the checks ($(cat "$work/run.txt" | head -1))"
