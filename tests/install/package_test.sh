#!/bin/sh
# The Debian packages (issue 11, item 2): build them, check what they hold, extract them into a
# temporary root with dpkg-deb -x and run case F from there alone.
#
# Usage: package_test.sh SRC_DIR BUILD_DIR DOMAIN
#   1. configure SRC as a package build (prefix /usr, units in /lib/systemd/system, no tests) in
#      BUILD/tests/install/package-build (kept, so a second run rebuilds only what changed),
#      build it and run cpack -G DEB;
#   2. exactly impact-docking, impact-docking-dev (and impact-docking-mpi when MPI is found),
#      each with the files of its part, the runtime's Depends from dpkg-shlibdeps (no Open MPI),
#      units naming /usr/bin;
#   3. dpkg-deb -x both into a temporary root; nothing there names the source or build tree;
#      with both trees hidden, relocated_run.sh (as the install test) on ROOT/usr: the outside
#      project against the -dev package, dock-sim and dock-launch (loopback, DOMAIN) from the
#      runtime package, all byte-identical to the in-tree dock-sim.
# lintian runs in its own test (lintian_test.sh) on the packages this one leaves.
# Exits 0 when every check holds, 1 naming the first that does not.
set -u
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) domain=$3
. "$src/tests/install/lib.sh"
fail() { echo "FAIL: $*"; exit 1; }
for t in cpack dpkg-deb dpkg-shlibdeps; do command -v $t >/dev/null || fail "$t is not installed (scripts/packages/package.txt)"; done

pb=$build/tests/install/package-build
t0=$(date +%s)
cmake -S "$src" -B "$pb" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
      -DDOCK_INSTALL_SYSTEMDUNITDIR=/lib/systemd/system -DDOCK_BUILD_TESTS=OFF >"$pb.log" 2>&1 &&
  cmake --build "$pb" -j2 >>"$pb.log" 2>&1 || { tail -30 "$pb.log"; fail "the package build"; }
rm -f "$pb"/*.deb
(cd "$pb" && cpack -G DEB) >>"$pb.log" 2>&1 || { tail -30 "$pb.log"; fail "cpack -G DEB"; }
echo "ok: package build and cpack in $(( $(date +%s) - t0 )) s"
# the files are compared byte for byte, revision included: both builds must be of the same sources
rev() { sed -n 's/.*"\(.*\)";$/\1/p' "$1/common/dock_revision.c"; }
[ "$(rev "$build")" = "$(rev "$pb")" ] || fail "the build tree is at revision $(rev "$build") but the sources at $(rev "$pb"): rebuild it (cmake --build) first"

# 2. the two packages and what each holds
run=$(ls "$pb"/impact-docking_*.deb 2>/dev/null) dev=$(ls "$pb"/impact-docking-dev_*.deb 2>/dev/null)
n=2 mpi=""
if [ -x "$pb/bin/dock-explore-mpi" ]; then
  n=3 mpi=$(ls "$pb"/impact-docking-mpi_*.deb 2>/dev/null)
  [ -n "$mpi" ] || fail "dock-explore-mpi was built but impact-docking-mpi is missing"
fi
[ -n "$run" ] && [ -n "$dev" ] && [ "$(ls "$pb"/*.deb | wc -l)" -eq $n ] || { ls "$pb"/*.deb; fail "expected impact-docking, impact-docking-dev (and -mpi with MPI)"; }
has() { dpkg-deb -c "$1" | awk '{print $6}' | grep -qx "$2" || fail "$(basename "$1") lacks $2"; }
hasnt() { ! dpkg-deb -c "$1" | awk '{print $6}' | grep -q "$2" || fail "$(basename "$1") holds $2"; }
for p in dock-sim dock-launch dock-plant dock-gnc dock-impedance dock-latch-monitor dock-recorder dock-doctor; do has "$run" "./usr/bin/$p"; done
has "$run" ./usr/share/impact_docking/cyclonedds-loopback.xml
has "$run" ./usr/share/impact_docking/avionics/cyclonedds-sim.xml
has "$run" ./usr/share/impact_docking/scenarios/case_F.ini
has "$run" ./lib/systemd/system/dock-plant.service
has "$run" ./usr/share/doc/impact-docking/copyright
hasnt "$run" '\.a$'
hasnt "$run" '^./usr/include'
has "$dev" ./usr/include/impact_docking/dock_run.h
has "$dev" ./usr/share/doc/impact-docking-dev/copyright
dpkg-deb -c "$dev" | awk '{print $6}' | grep -Eq '^./usr/lib/[^/]+/libdock_plant\.a$' || fail "dev lacks usr/lib/ARCH/libdock_plant.a"
dpkg-deb -c "$dev" | awk '{print $6}' | grep -Eq '/cmake/ImpactDocking/ImpactDockingConfigVersion\.cmake$' || fail "dev lacks the CMake version file"
dpkg-deb -c "$dev" | awk '{print $6}' | grep -Eq '/pkgconfig/impact_docking\.pc$' || fail "dev lacks impact_docking.pc"
hasnt "$dev" '^./usr/bin'
hasnt "$run" 'dock-explore-mpi'
[ -z "$mpi" ] || { has "$mpi" ./usr/bin/dock-explore-mpi; has "$mpi" ./usr/share/doc/impact-docking-mpi/copyright; }
deps=$(dpkg-deb -f "$run" Depends)
echo "$deps" | grep -q 'libc6' && echo "$deps" | grep -q 'libddsc' || fail "runtime Depends lacks dpkg-shlibdeps' libc6 and libddsc: '$deps'"
! echo "$deps" | grep -q 'openmpi' || fail "runtime Depends on Open MPI (dock-explore-mpi belongs in impact-docking-mpi): '$deps'"
echo "ok: $(basename "$run") Depends: $deps"
[ -z "$mpi" ] || echo "ok: $(basename "$mpi") Depends: $(dpkg-deb -f "$mpi" Depends)"
echo "ok: $(basename "$dev") Depends: $(dpkg-deb -f "$dev" Depends)"

tmp=$(mktemp -d /tmp/dock-package.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
dpkg-deb -x "$run" "$tmp/root" && dpkg-deb -x "$dev" "$tmp/root" || fail "dpkg-deb -x"
grep -q '^ExecStart=/usr/bin/dock-plant ' "$tmp/root/lib/systemd/system/dock-plant.service" || fail "dock-plant.service does not run /usr/bin/dock-plant"
grep -q '^EnvironmentFile=/etc/impact_docking/dock.env' "$tmp/root/lib/systemd/system/dock-plant.service" || fail "dock-plant.service does not read /etc/impact_docking/dock.env"
no_tree_paths "$src" "$build" "$tmp/root" || exit 1
echo "ok: extracted into $tmp/root; no file names $src or $build"

# 3. the extracted packages alone
prepare_tmp "$src" "$build" "$tmp" || fail "in-tree dock-sim or copies"
run_hidden "$src" "$build" "$tmp" "$tmp/root/usr" "$domain" || fail "the run from the extracted packages (above)"

# 4. -dev alone: an outside project finds and builds against it (its config once checked for the
# runtime package's data folder, which -dev does not ship)
dpkg-deb -x "$dev" "$tmp/devroot" || fail "dpkg-deb -x of -dev"
[ ! -d "$tmp/devroot/usr/share/impact_docking" ] || fail "-dev ships share/impact_docking: the test shows nothing"
cmake -S "$src/tests/install/consumer" -B "$tmp/dev-consumer" -DCMAKE_PREFIX_PATH="$tmp/devroot/usr" >"$tmp/dev-consumer.log" 2>&1 &&
  cmake --build "$tmp/dev-consumer" >>"$tmp/dev-consumer.log" 2>&1 ||
  { tail -n 15 "$tmp/dev-consumer.log"; fail "find_package(ImpactDocking) with only -dev extracted"; }
echo "ok: an outside project builds with find_package(ImpactDocking) and only -dev extracted"
echo "ok: package test in $(( $(date +%s) - t0 )) s"
