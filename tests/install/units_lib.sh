# Sourced by the unit tests (systemd_verify.sh, systemd_security.sh): install BUILD_DIR into a
# temporary root and find its five dock-*.service units. Sets tmp (removed at exit), root, units;
# defines fail. Usage: . units_lib.sh; install_units BUILD_DIR
fail() { echo "FAIL: $*"; exit 1; }
install_units() {
  command -v systemd-analyze >/dev/null || fail "systemd-analyze missing (package systemd, scripts/packages/package.txt)"
  tmp=$(mktemp -d) || exit 1
  trap 'rm -rf "$tmp"' EXIT
  root=$tmp/root
  DESTDIR=$root cmake --install "$1" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install failed"; }
  units=$(find "$root" -name 'dock-*.service' | sort)
  n=$(echo "$units" | grep -c .)
  [ "$n" -eq 5 ] || fail "$n units installed, expected 5: $units"
}
