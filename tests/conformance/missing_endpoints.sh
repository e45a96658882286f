#!/bin/sh
# On an empty domain dock-doctor names every documented endpoint as missing and exits 1.
# Usage: missing_endpoints.sh BIN DOMAIN
set -u
out=$("$1/dock-doctor" --domain "$2" --listen 0.5)
rc=$?
echo "$out"
[ $rc -eq 1 ] || { echo "FAIL: exit $rc, expected 1"; exit 1; }
for re in "MISSING: no writer of ScenarioParams from dock-gnc" "MISSING: no reader of ProbeSensor in dock-impedance" \
          "PROBLEM: no participant at all on domain $2"; do
  echo "$out" | grep -q "$re" || { echo "FAIL: no /$re/"; exit 1; }
done
echo "ok: missing endpoints named, exit 1"
