#!/bin/sh
# Print the verdict of each reference case A-F (scenarios/) as a Markdown table, from dock-sim.
set -eu
cd "$(dirname "$0")/.."
sim=./build/bin/dock-sim
echo "| case | U [m/s] | verdict | contacts | U_rel_pre [m/s] | U_rel_post_first [m/s] | y3 peak after impact 1 [m] |"
echo "|---|---|---|---|---|---|---|"
for c in A B C D E F; do
  $sim --scenario scenarios/case_$c.ini "$@" | awk -v c="$c" '
    /^verdict/ {v=$2} /^U / {u=$2} /^contacts/ {n=$2} /^U_rel_pre/ {pre=$2}
    /^U_rel_post_first/ {post=$2} /^y3 peak/ {y=$5}
    END {printf "| %s | %s | %s | %s | %s | %s | %s |\n", c, u, v, n, pre, post, y}'
done
