#!/bin/sh
# docs/dds-topics.md must hold exactly what dock-qos-table prints, between its markers.
# Usage: check_qos_doc.sh DOCK_QOS_TABLE DOC
set -u
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
"$1" >"$tmp/table.md" || exit 1
sed -n '/<!-- BEGIN dock-qos-table -->/,/<!-- END dock-qos-table -->/p' "$2" | sed '1d;$d' >"$tmp/doc.md"
if ! cmp -s "$tmp/table.md" "$tmp/doc.md"; then
  echo "FAIL: $2 differs from dock-qos-table; regenerate the block between the markers:"
  diff "$tmp/doc.md" "$tmp/table.md"
  exit 1
fi
echo "ok: $2 matches the QoS table"
