#!/bin/sh
# Install the Debian 12 packages the project needs, only those missing (needs root).
# The lists are scripts/packages/*.txt, one file per area ('#' starts a comment).
set -eu
cd "$(dirname "$0")"
packages=$(cat packages/*.txt | sed 's/#.*//')
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" && continue
  # provided by an installed package (NodeSource's nodejs provides npm, and conflicts with Debian's)
  dpkg-query -W -f='${db:Status-Abbrev} ${Provides}\n' 2>/dev/null | grep '^ii' | grep -qE "[ ,]$p( |,|$)" && continue
  missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq $missing
fi

# dock-console's web files (Open MCT) and its browser test's driver, from the committed lock file,
# when node_modules is missing or older than the lock (npm records what it installed there).
console=../components/console
if [ ! -f "$console/node_modules/.package-lock.json" ] || [ "$console/package-lock.json" -nt "$console/node_modules/.package-lock.json" ]; then
  echo "npm ci in components/console (Open MCT, playwright-core)"
  (cd "$console" && npm ci --no-audit --no-fund)
fi
