#!/bin/sh
# Run a test whose premise depends on timing (a sanitized build's controller stalled before the
# kill, a lease lapse before the approach) up to TRIES times: a try whose premise failed is run
# again from the start, so that a premise that fails by chance does not fail CI, and one that fails
# every time still does. The test says its premise failed with tests/skip.sh's dock_skip: exit 77,
# or 75 under DOCK_NO_SKIP with DOCK_PREMISE_TRIES set (this script sets it). After TRIES such tries:
# exit 77 (a skip) on a developer's machine, 1 (a failure) under CI (DOCK_NO_SKIP).
# Usage: retry_premise.sh TRIES COMMAND [ARG...]
set -u
tries=$1
shift
export DOCK_PREMISE_TRIES="$tries"
i=1
while :; do
  "$@"
  rc=$?
  [ $rc -ne 75 ] && [ $rc -ne 77 ] && exit $rc
  [ $i -ge "$tries" ] && break
  echo "retry_premise.sh: the premise failed in try $i of $tries; running the test again"
  i=$((i + 1))
done
if [ -n "${DOCK_NO_SKIP:-}" ]; then
  echo "FAIL: the premise failed in each of $tries tries (skips are failures under CI)"
  exit 1
fi
exit 77
