#!/bin/sh
# dock-launch's lockstep run without dock-recorder (bench_dds.sh part 7, the "no recorder" lever): the
# four other processes with the flags dock-launch would pass them, dock-plant with --no-recorder so
# that its start gate does not wait for a recorder. Takes the flags bench_dds.sh gives dock-launch;
# --no-plot and --out DIR are dock-launch's own and are left out. Exit status: the plant's; 3 if a
# process is missing.
bin=$(cd "$(dirname "$0")/../build/bin" && pwd) || { echo "launch_no_recorder: no build/bin"; exit 3; }
args=""
while [ $# -gt 0 ]; do
  case $1 in
    --no-plot) shift ;;
    --out) shift 2 ;;
    *) args="$args '$(printf '%s' "$1" | sed "s/'/'\\\\''/g")'"; shift ;;
  esac
done
pids=""
for c in dock-gnc dock-impedance dock-latch-monitor; do
  [ -x "$bin/$c" ] || { echo "launch_no_recorder: $bin/$c missing"; exit 3; }
  eval "\"$bin/$c\" $args" & pids="$pids $!"
done
rc=0
eval "\"$bin/dock-plant\" --no-recorder $args" || rc=$?
for p in $pids; do wait "$p" || true; done
exit $rc
