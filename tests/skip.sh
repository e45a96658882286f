# Sourced by the tests that may skip: dock_skip REASON. A test that cannot show what it tests
# skips (CTest's SKIP_RETURN_CODE 77) on a developer's machine; under .ci/run (DOCK_NO_SKIP=1)
# the same premise failing is a failure, so CI never reports as passed a test it did not run.
dock_skip() {
  if [ -n "${DOCK_NO_SKIP:-}" ] && [ -n "${DOCK_PREMISE_TRIES:-}" ]; then
    echo "premise failed: $* (tests/retry_premise.sh runs the test again)"
    exit 75
  fi
  if [ -n "${DOCK_NO_SKIP:-}" ]; then
    echo "FAIL: this test would skip, and skips are failures under CI (DOCK_NO_SKIP): $*"
    exit 1
  fi
  echo "SKIPPED: $*"
  exit 77
}
