#!/bin/sh
# docs/conformance.md must hold exactly what `dock-doctor --markdown` prints (from the one QoS
# table and the IDL's compiled descriptors), between its markers.
# Usage: check_conformance_doc.sh DOCK_DOCTOR DOC
set -u
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
"$1" --markdown >"$tmp/table.md" || exit 1
sed -n '/<!-- BEGIN dock-doctor --markdown -->/,/<!-- END dock-doctor --markdown -->/p' "$2" | sed '1d;$d' >"$tmp/doc.md"
if ! cmp -s "$tmp/table.md" "$tmp/doc.md"; then
  echo "FAIL: $2 differs from dock-doctor --markdown; regenerate the block between the markers:"
  diff "$tmp/doc.md" "$tmp/table.md"
  exit 1
fi
echo "ok: $2 matches the code"
