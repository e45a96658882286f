#!/bin/sh
# Install what is missing, build, and run the main job: the paper's case F as five processes over
# Cyclone DDS on loopback (dock-launch), with its figures.
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build
cmake --build build -j2
mkdir -p out
./build/bin/dock-launch --out out/case_F
