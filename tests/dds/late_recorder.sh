#!/bin/sh
# A recorder that starts 3 s after dock-gnc published the scenario and the plan still gets
# both (TRANSIENT_LOCAL), and the run's files are still dock-sim's.
# Usage: late_recorder.sh BIN_DIR WORK DOMAIN
set -u
bin=$1 work=$2 domain=$3
here=$(dirname "$0")
sh "$here/launch_vs_sim.sh" identical "$bin" "$work" "$domain" --delay-recorder 3 -- --set U=0.7 || exit 1
# the order of the log proves the recorder joined after the publication
pub=$(grep -n "dock-gnc: scenario .* published" "$work/dds.err" | cut -d: -f1)
start=$(grep -n "dock-recorder: STARTING" "$work/dds.err" | cut -d: -f1)
got=$(grep -c "dock-recorder: got ScenarioParams [0-9a-f]* and ApproachPlan" "$work/dds.err")
echo "published at log line $pub, recorder started at line $start, got: $got"
[ -n "$pub" ] && [ -n "$start" ] && [ "$start" -gt "$pub" ] && [ "$got" -eq 1 ] || { echo "FAIL"; cat "$work/dds.err"; exit 1; }
