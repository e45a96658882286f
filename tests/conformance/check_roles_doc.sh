#!/bin/sh
# docs/roles.md must be exactly what `dock-conformance --contract` prints (from the QoS table, the
# IDL and each reference program's --help); regenerate it with that command.
# Usage: check_roles_doc.sh DOCK_CONFORMANCE DOC
set -u
tmp=$(mktemp) || exit 1
trap 'rm -f "$tmp"' EXIT
"$1" --contract >"$tmp" || { echo "FAIL: $1 --contract exited $?"; exit 1; }
[ "$(wc -l <"$tmp")" -gt 100 ] || { echo "FAIL: the contract has only $(wc -l <"$tmp") lines"; exit 1; }
if ! cmp -s "$tmp" "$2"; then
  echo "FAIL: $2 differs from dock-conformance --contract; regenerate it:"
  diff "$2" "$tmp" | head -n 20
  exit 1
fi
echo "ok: $2 is the contract the code gives"
