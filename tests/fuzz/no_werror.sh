#!/bin/sh
# Compiler launcher of the test-made fuzz build (run_fuzz.sh build): the build looks for crashes,
# not for warnings that only clang gives, so they are shown but do not stop it (-Wno-error last).
exec "$@" -Wno-error
