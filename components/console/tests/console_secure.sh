#!/bin/sh
# dock-console with DDS Security: the console identity of deploy/security/grants.txt (subscribe *,
# no publication) reads the secured stack (every component with its own identity, as
# tests/security/security_test.sh runs it): every LatchSensor sample of the run reaches it.
# usage: console_secure.sh SRC BIN WORK DOMAIN PORT
set -u
src=$1 bin=$2 work=$3 domain=$4 port=$5
rm -rf "$work" && mkdir -p "$work/roles"
sh "$src/deploy/security/make-test-pki.sh" "$work/pki" >"$work/pki.log" 2>&1 || { echo "FAIL: make-test-pki.sh: $(tail -3 "$work/pki.log")"; exit 1; }
"$bin/dock-console" --domain "$domain" --dds-config "$work/pki/dock-console/cyclonedds.xml" --listen "127.0.0.1:$port" \
  >"$work/console.out" 2>"$work/console.err" &
console=$!
trap 'kill -TERM $console 2>/dev/null; wait $console' EXIT
for _ in $(seq 100); do grep -q "serving http" "$work/console.out" 2>/dev/null && break; sleep 0.1; done
grep -q "serving http" "$work/console.out" || { echo "FAIL: the secure console did not start: $(cat "$work/console.err")"; exit 1; }
replace=""
for r in dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder; do
  ln -sf "$src/tests/security/secure_role.sh" "$work/roles/$r"
  replace="$replace --replace $r=$work/roles/$r"
done
# shellcheck disable=SC2086
DOCK_SEC_DIR=$work/pki DOCK_REAL_BIN=$bin "$bin/dock-launch" --domain "$domain" --no-plot --timeout 90 --startup-timeout 20 \
  $replace --out "$work/run" >"$work/launch.out" 2>"$work/launch.err" || { echo "FAIL: the secured stack: $(tail -3 "$work/launch.err")"; exit 1; }
rows=$(($(wc -l <"$work/run/trajectory.csv") - 1))
sleep 1 # the last samples on their way
got=$(/usr/bin/python3 -c "import json, sys, urllib.request; print(json.load(urllib.request.urlopen(sys.argv[1], timeout=10))['samples']['LatchSensor'])" \
  "http://127.0.0.1:$port/api/status") || { echo "FAIL: no status from the console"; exit 1; }
grep -q "Not Allowed\|cannot create" "$work/console.err" && { echo "FAIL: $(cat "$work/console.err")"; exit 1; }
[ "$got" -eq "$rows" ] || { echo "FAIL: the secure console got $got LatchSensor samples of the run's $rows"; exit 1; }
echo "ok: with the console identity, dock-console read all $got LatchSensor samples of the secured run"
