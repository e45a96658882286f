#!/bin/sh
# Install, relocate, and use the install with the sources hidden (issue 11, items 1 and 2).
#
# Usage: install_test.sh SRC_DIR BUILD_DIR DOMAIN
#   1. cmake --install into a temporary prefix, then move the whole tree elsewhere;
#   2. no file of the moved tree may name the source or build directory (grep);
#   3. with the source and build trees hidden (lib.sh, run_hidden), relocated_run.sh builds the
#      outside project tests/install/consumer against the moved tree (CMake and pkg-config), runs
#      case F through the installed library, the installed dock-sim and dock-launch (loopback,
#      DOMAIN), and checks all of them byte for byte against the in-tree dock-sim's files.
# Exits 0 when every check holds, 1 naming the first that does not.
set -u
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) domain=$3
. "$src/tests/install/lib.sh"
fail() { echo "FAIL: $*"; exit 1; }

tmp=$(mktemp -d /tmp/dock-install.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --strip --prefix "$tmp/stage" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install"; }
mkdir -p "$tmp/elsewhere" && mv "$tmp/stage" "$tmp/elsewhere/impact_docking" || fail "cannot move the install"
root=$tmp/elsewhere/impact_docking
[ -x "$root/bin/dock-sim" ] && [ -x "$root/bin/dock-launch" ] || fail "dock-sim or dock-launch not installed in bin/"
no_tree_paths "$src" "$build" "$root" || exit 1
echo "ok: installed and moved to $root; no installed file names $src or $build"

prepare_tmp "$src" "$build" "$tmp" || fail "in-tree dock-sim or copies"
run_hidden "$src" "$build" "$tmp" "$root" "$domain" || fail "the relocated run (above)"
