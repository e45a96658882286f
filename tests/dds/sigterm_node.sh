#!/bin/sh
# SIGTERM makes a node finish its step and leave: exit status 3, one line saying so.
# Usage: sigterm_node.sh PROGRAM DOMAIN
set -u
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
"$1" --domain "$2" --startup-timeout 30 2>"$tmp/err" &
pid=$!
i=0
while [ $i -lt 100 ] && ! grep -q "WAITING" "$tmp/err"; do sleep 0.1; i=$((i + 1)); done
kill -TERM "$pid"
wait "$pid"
rc=$?
cat "$tmp/err"
[ $rc -eq 3 ] && grep -q "stopped by signal 15" "$tmp/err" || { echo "FAIL: exit $rc"; exit 1; }
echo "ok: exit 3 after SIGTERM"
