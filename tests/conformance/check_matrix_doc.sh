#!/bin/sh
# The vendor-by-role matrix in docs/conformance.md (between its BEGIN and END markers) must be
# exactly what `dock-conformance --matrix` makes of the kit tests' JUnit reports of this run;
# regenerate it with that command (the list of reports is in tests/interop/CMakeLists.txt).
# Usage: check_matrix_doc.sh DOCK_CONFORMANCE DOC JUNIT...
set -u
kit=$1 doc=$2
shift 2
tmp=$(mktemp) && want=$(mktemp) || exit 1
trap 'rm -f "$tmp" "$want"' EXIT
"$kit" --matrix "$@" >"$tmp" || { echo "FAIL: $kit --matrix exited $? (a kit test wrote no report?)"; exit 1; }
sed -n '/<!-- BEGIN dock-conformance --matrix -->/,/<!-- END dock-conformance --matrix -->/p' "$doc" | sed '1d;$d' >"$want"
[ -s "$want" ] || { echo "FAIL: $doc has no matrix between its BEGIN/END dock-conformance --matrix markers"; exit 1; }
if ! cmp -s "$tmp" "$want"; then
  echo "FAIL: the matrix in $doc differs from the reports of this run:"
  diff "$want" "$tmp"
  exit 1
fi
echo "ok: the matrix in $doc is the one the $# reports give"
cat "$tmp"
