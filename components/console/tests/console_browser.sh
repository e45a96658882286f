#!/bin/sh
# The console in headless chromium (console_browser.mjs): dock-console on loopback, the page opened,
# then a run of case F from 3.3 m (contact at about 6 s of its time) started by dock-launch on the
# same domain, in real time or lockstep (MODE, default realtime); the page's screenshot lands in
# WORK/console.png.
# usage: console_browser.sh BIN WORK DOMAIN PORT [MODE]
set -u
bin=$1 work=$2 domain=$3 port=$4 mode=${5:-realtime}
here=$(dirname "$0")
rm -rf "$work" && mkdir -p "$work"
command -v node >/dev/null || { echo "FAIL: node is not installed (scripts/install-deps.sh)"; exit 1; }
[ -x /usr/bin/chromium ] || { echo "FAIL: /usr/bin/chromium is not installed (scripts/install-deps.sh)"; exit 1; }
"$bin/dock-console" --domain "$domain" --listen "127.0.0.1:$port" >"$work/console.out" 2>"$work/console.err" &
console=$!
for _ in $(seq 100); do grep -q "serving http" "$work/console.out" 2>/dev/null && break; sleep 0.1; done
grep -q "serving http://127.0.0.1:$port/" "$work/console.out" || { echo "FAIL: no console: $(cat "$work/console.err")"; kill "$console"; exit 1; }
node "$here/console_browser.mjs" "http://127.0.0.1:$port/" "$work/console.png" "$work/run/summary.json" 150 \
  "$bin/dock-launch" --out "$work/run" --time "$mode" --domain "$domain" --no-plot --set x2_0=-3
rc=$?
kill -TERM "$console"
wait "$console"
[ $rc -eq 0 ] || { echo "FAIL: the browser's checks (above)"; exit 1; }
echo "ok: the page showed the $mode run live and its verdict; screenshot $work/console.png"
