#!/bin/sh
# Install what is missing, build, and run every test (CTest).
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build
cmake --build build -j2
# CTest's own JUnit report of the whole suite, for a CI system to read (issue 14, item 5)
ctest --test-dir build -j2 --output-on-failure --timeout 600 --output-junit "$PWD/build/ctest-junit.xml"
