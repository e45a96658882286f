#!/bin/sh
# dock-console's dictionary against the generated IDL field table (check_dictionary), and its
# participant read from discovery by dock-doctor: readers of every topic, no writer at all; its
# HTTP port listens on loopback alone.
# usage: console_readonly.sh BIN TBIN WORK DOMAIN PORT
set -u
bin=$1 tbin=$2 work=$3 domain=$4 port=$5
rm -rf "$work" && mkdir -p "$work"
"$bin/dock-console" --domain "$domain" --docking-id 7 --listen "127.0.0.1:$port" >"$work/console.out" 2>"$work/console.err" &
console=$!
trap 'kill -TERM $console 2>/dev/null; wait $console' EXIT
for _ in $(seq 100); do grep -q "serving http" "$work/console.out" 2>/dev/null && break; sleep 0.1; done
/usr/bin/python3 -c "import sys, urllib.request; sys.stdout.buffer.write(urllib.request.urlopen(sys.argv[1], timeout=10).read())" \
  "http://127.0.0.1:$port/api/dictionary" >"$work/dictionary.json" || { echo "FAIL: no dictionary: $(cat "$work/console.err")"; exit 1; }
"$tbin/check_dictionary" "$work/dictionary.json" 7 || exit 1
# nothing listens beyond loopback: the port's listening sockets (/proc/net/tcp*) are 127.0.0.1's
where=$(/usr/bin/python3 -c "
import sys
port = '%04X' % int(sys.argv[1])
for f in ('/proc/net/tcp', '/proc/net/tcp6'):
    for line in open(f).readlines()[1:]:
        local, state = line.split()[1], line.split()[3]
        if state == '0A' and local.endswith(':' + port): print(local.split(':')[0])
" "$port")
[ "$where" = "0100007F" ] || { echo "FAIL: port $port listens on '$where' (hex), not on 127.0.0.1 alone"; exit 1; }
echo "ok: port $port listens on 127.0.0.1 only"
# only the console is on the domain: the doctor finds the stack missing (exit 1) but lists it
"$bin/dock-doctor" --domain "$domain" --docking-id 7 --listen 2 >"$work/doctor.out" 2>&1
line=$(grep -E "^  dock-console " "$work/doctor.out")
[ -n "$line" ] || { echo "FAIL: dock-doctor did not see dock-console:"; cat "$work/doctor.out"; exit 1; }
echo "dock-doctor: $line"
echo "$line" | grep -qE " 0 writers, 11 readers" || { echo "FAIL: dock-console is not read-only (0 writers, 11 readers)"; exit 1; }
echo "ok: dock-console reads every topic and writes none"
