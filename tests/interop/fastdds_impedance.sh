#!/bin/sh
# Fast DDS (a second vendor) in dock-impedance's role: the Cyclone plant, monitor, gnc and
# recorder with dock-fastdds-impedance (same control law) latch case F with dock-sim's verdict,
# and the trajectory is dock-sim's byte for byte.
# Usage: fastdds_impedance.sh BIN TBIN WORK DOMAIN PROFILE   (runs itself in a network namespace)
set -u
bin=$1 tbin=$2 work=$3 domain=$4 profile=$5
here=$(dirname "$0")
[ -n "${IOP_MISSING:-}" ] && { echo "FAIL: $IOP_MISSING"; exit 1; }
. "$here/netns.sh"
in_netns "$0" "$@"
export FASTRTPS_DEFAULT_PROFILES_FILE=$profile
sh "$here/../dds/launch_vs_sim.sh" identical "$bin" "$work" "$domain" \
  --replace "dock-impedance=$tbin/dock-fastdds-impedance" -- || exit 1
grep -q "dock-impedance: RUNNING (step 0): answering ProbeSensor with ActuatorCommand (Fast DDS)" "$work/dds.err" ||
  { echo "FAIL: the Fast DDS peer did not run"; cat "$work/dds.err"; exit 1; }
grep "verdict" "$work/dds.txt"
echo "ok: case F with the Fast DDS impedance controller: same verdict and trajectory as dock-sim"
