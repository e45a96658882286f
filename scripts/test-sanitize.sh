#!/bin/sh
# The sanitizer CI job (issue 5, item 5): build the whole project with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DDOCK_SANITIZE=ON) in build-asan and run the whole CTest suite
# there. Any sanitizer report aborts the process that made it (-fno-sanitize-recover=all), so
# the test that ran it fails. The fuzz targets and valgrind run in the normal build's suite.
#
# Usage: scripts/test-sanitize.sh [BUILD_DIR]   (default build-asan)
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
dir=${1:-build-asan}
# Leaks are errors; a report names the file and line; UBSan prints the stack. A sanitizer report
# exits 86, a status no test expects (negative tests expect 1 or 2): it can never pass as an
# expected failure.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:exitcode=86}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:exitcode=86}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-exitcode=86}"
cmake -S . -B "$dir" -DDOCK_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$dir" -j2
# Sanitized processes are slower: the DDS tests' own timeouts are generous; ctest's is a backstop.
case $dir in /*) junit=$dir/ctest-junit.xml ;; *) junit=$PWD/$dir/ctest-junit.xml ;; esac
ctest --test-dir "$dir" -j2 --output-on-failure --timeout 900 --output-junit "$junit"
