#!/bin/sh
# Install what is missing, build, and run every test (CTest).
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build
cmake --build build -j2
ctest --test-dir build -j2 --output-on-failure --timeout 600
