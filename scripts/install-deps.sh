#!/bin/sh
# Install the Debian 12 packages the project needs, only those missing (needs root).
# The lists are scripts/packages/*.txt, one file per area ('#' starts a comment).
set -eu
cd "$(dirname "$0")"
packages=$(cat packages/*.txt | sed 's/#.*//')
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq $missing
fi
