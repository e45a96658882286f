#!/bin/sh
# Benchmark of dock-explore (issue 4): the whole figure-4 study, simulations per second per core,
# and the scaling from 1 to 2 threads and from 1 to 2 MPI ranks. Prints figures; no pass/fail.
#
# Usage: bench/bench_explore.sh [BUILD_DIR] [REPEATS]   (default: build, 3; the best of REPEATS is kept)
# Targets (issue 4): the whole fig4 study < 10 s on this 2-core machine; >= 1.8x from 1 to 2 cores.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
reps=${2:-3}
bin=$build/bin
[ -x "$bin/dock-explore" ] || { echo "bench_explore: $bin/dock-explore not built" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/bench_explore.XXXXXX")
trap 'rm -rf "$work"' EXIT

# Best wall time (s) of REPEATS runs of the whole study; the program prints "fig4: N simulations in T s".
best() {
  b=""
  n=""
  i=0
  while [ "$i" -lt "$reps" ]; do
    start=$(date +%s.%N)
    "$@" --out "$work/o" --quiet >/dev/null 2>"$work/err"
    end=$(date +%s.%N)
    t=$(awk "BEGIN { print $end - $start }")
    n=$(sed -n 's/.*fig4: \([0-9]*\) simulations.*/\1/p' "$work/err")
    if [ -z "$b" ] || [ "$(awk "BEGIN { print ($t < $b) }")" -eq 1 ]; then b=$t; fi
    i=$((i + 1))
  done
  echo "$b $n"
}

echo "dock-explore fig4 benchmark: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
set -- $(best "$bin/dock-explore" fig4 --threads 1); t1=$1; sims=$2
set -- $(best "$bin/dock-explore" fig4 --threads 2); t2=$1
printf '%-44s %s\n' "simulations in the fig4 study" "$sims"
printf '%-44s %.2f s\n' "fig4 wall time, 1 thread" "$t1"
printf '%-44s %.2f s   (target < 10 s)\n' "fig4 wall time, 2 threads" "$t2"
printf '%-44s %.0f\n' "simulations per second per core (1 thread)" "$(awk "BEGIN { print $sims / $t1 }")"
printf '%-44s %.0f\n' "simulations per second per core (2 threads)" "$(awk "BEGIN { print $sims / $t2 / 2 }")"
printf '%-44s %.2fx  (target >= 1.8x)\n' "speed-up 1 -> 2 threads" "$(awk "BEGIN { print $t1 / $t2 }")"

if [ -x "$bin/dock-explore-mpi" ] && command -v mpirun >/dev/null 2>&1; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  # Loopback and shared memory only: this machine has no other network.
  mpi="mpirun --oversubscribe --mca btl self,vader --mca oob_tcp_if_include lo --mca btl_tcp_if_include lo"
  set -- $(best $mpi -np 1 "$bin/dock-explore-mpi" fig4 --threads 1); m1=$1
  set -- $(best $mpi -np 2 "$bin/dock-explore-mpi" fig4 --threads 1); m2=$1
  printf '%-44s %.2f s\n' "fig4 wall time, mpirun -np 1 (1 thread/rank)" "$m1"
  printf '%-44s %.2f s\n' "fig4 wall time, mpirun -np 2 (1 thread/rank)" "$m2"
  printf '%-44s %.2fx  (includes mpirun start-up)\n' "speed-up 1 -> 2 MPI ranks" "$(awk "BEGIN { print $m1 / $m2 }")"
else
  echo "MPI: dock-explore-mpi or mpirun missing (apt-get install libopenmpi-dev openmpi-bin): ranks not measured"
fi
