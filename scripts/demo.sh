#!/bin/sh
# Install what is missing, build, and run the main job: the paper's case F as five processes over
# Cyclone DDS on loopback (dock-launch), with its figures, in runs/START-dock1/.
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build
cmake --build build -j2
# each run in a new folder of runs/, named by its start and docking id (never overwritten; the
# "output" line names it)
./build/bin/dock-launch --runs runs
