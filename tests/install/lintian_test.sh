#!/bin/sh
# lintian on the packages package_test.sh built: no error (warnings are printed; the accepted
# ones are listed in docs/decisions.md, "Install layout").
# Usage: lintian_test.sh PACKAGE_BUILD_DIR. Exits 0, or 1 on an error and without lintian (CI installs it: scripts/packages/package.txt).
set -u
command -v lintian >/dev/null 2>&1 || { echo "FAIL: lintian is not installed (scripts/packages/package.txt)"; exit 1; }
debs=$(ls "$1"/*.deb 2>/dev/null) || { echo "FAIL: no packages in $1 (package_test.sh makes them)"; exit 1; }
# shellcheck disable=SC2086
out=$(lintian --fail-on error --no-tag-display-limit $debs 2>&1)
rc=$?
printf '%s\n' "$out"
# exit 1: a tag at the --fail-on level; anything else but 0: lintian itself failed
if [ $rc -eq 1 ] || printf '%s\n' "$out" | grep -q '^E: '; then echo "FAIL: lintian reports errors"; exit 1; fi
[ $rc -eq 0 ] || { echo "FAIL: lintian exited $rc"; exit 1; }
echo "ok: lintian: no errors ($(printf '%s\n' "$out" | grep -c '^W: ') warnings)"
