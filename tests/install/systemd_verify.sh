#!/bin/sh
# The systemd units as installed (issue 10 and issue 11 item 3): the build tree installed with
# DESTDIR into a temporary root, the host's own systemd units copied beside them (the targets the
# units name: verify loads the whole dependency tree from that root), then
# `systemd-analyze verify --root=ROOT` on every installed dock-*.service. Any word from it fails
# the test, not only its exit status: systemd 252 exits 0 on an unknown key or a value it cannot
# parse ("ignoring"). verify also fails when an ExecStart= binary is missing at the path the
# unit names (under the root). Then the documented semantics verify does not judge:
#   SuccessExitStatus=3 (a node stopped by SIGTERM exits 3: systemctl stop is a success);
#   no LimitMEMLOCK= unless the unit passes --rt-priority (dds/dock_rt.c locks memory only then);
#   the recorder's --runs (a new folder per run in it) is under /var/lib/dock, created by StateDirectory=dock; no unit names a
#   ReadWritePaths= that nothing creates; a Restart=no unit claims no rejoin or restart settings;
#   Type=notify with WatchdogSec= (dds/dock_sd.c notifies); User= and Group= the unit's own role
#   (dock-plant runs as dock-plant), a user the installed sysusers.d file creates, no two units
#   one user; secured as shipped (--security-dir of the host's keystore, no --dds-config beside it); real-time priority from the unit (CPUSchedulingPolicy=fifo, a
#   LimitRTPRIO= ceiling equal to CPUSchedulingPriority=); each of the four role targets wants
#   units that are installed, and every unit is wanted by exactly one.
# Usage: systemd_verify.sh BUILD_DIR
set -u
build=$1
. "$(dirname "$0")/units_lib.sh"
install_units "$build"
targets=$(find "$root" -name 'dock-*.target' | sort)
nt=$(echo "$targets" | grep -c .)
[ "$nt" -eq 4 ] || fail "$nt targets installed, expected 4 (gnc, chaser, target, sim): $targets"
hostunits=/usr/lib/systemd/system
[ -f "$hostunits/sysinit.target" ] || fail "no $hostunits/sysinit.target on this host"
mkdir -p "$root/usr/lib/systemd" && cp -a "$hostunits" "$root/usr/lib/systemd/" || fail "cannot copy the host's units"
# shellcheck disable=SC2086
systemd-analyze verify --root="$root" $units $targets >"$tmp/verify.out" 2>&1
rc=$?
sed "s|$root||g" "$tmp/verify.out"
[ $rc -eq 0 ] || fail "systemd-analyze verify exited $rc"
[ ! -s "$tmp/verify.out" ] || fail "systemd-analyze verify reported the lines above"
echo "systemd-analyze verify --root: $n units and $nt targets, no complaint ($(systemd-analyze --version | head -n 1))"
bad=0
for u in $units; do
  name=$(basename "$u")
  exec_line=$(grep '^ExecStart=' "$u")
  grep -qx 'SuccessExitStatus=3' "$u" || { echo "FAIL: $name: no SuccessExitStatus=3 (a SIGTERM stop exits 3)"; bad=1; }
  if grep -q '^LimitMEMLOCK=' "$u" && ! echo "$exec_line" | grep -q -- '--rt-priority'; then
    echo "FAIL: $name: LimitMEMLOCK= but nothing locks memory (no --rt-priority)"; bad=1
  fi
  for p in $(sed -n 's/^ReadWritePaths=//p' "$u"); do
    echo "FAIL: $name: ReadWritePaths=$p (a path nothing creates fails the start under ProtectSystem=strict)"; bad=1
  done
  if grep -qx 'Restart=no' "$u"; then
    grep -Eq '^(RestartSec|RestartPreventExitStatus)=' "$u" && { echo "FAIL: $name: restart settings next to Restart=no"; bad=1; }
    grep -qi 'rejoin' "$u" && { echo "FAIL: $name: claims a rejoin next to Restart=no"; bad=1; }
  fi
  grep -qx 'Type=notify' "$u" || { echo "FAIL: $name: not Type=notify"; bad=1; }
  grep -Eqx 'WatchdogSec=[1-9][0-9]*(ms|s)?' "$u" || { echo "FAIL: $name: no WatchdogSec="; bad=1; }
  role=${name%.service}
  grep -qx "User=$role" "$u" && grep -qx "Group=$role" "$u" || { echo "FAIL: $name: not User=$role and Group=$role"; bad=1; }
  echo "$exec_line" | grep -q -- " --security-dir [^ ]*/keystore " && ! echo "$exec_line" | grep -q -- '--dds-config' ||
    { echo "FAIL: $name: not secured as shipped (--security-dir .../keystore alone)"; bad=1; }
  prio=$(sed -n 's/^CPUSchedulingPriority=//p' "$u")
  grep -qx 'CPUSchedulingPolicy=fifo' "$u" && [ -n "$prio" ] || { echo "FAIL: $name: no fifo priority from the unit"; bad=1; }
  grep -qx "LimitRTPRIO=$prio" "$u" || { echo "FAIL: $name: LimitRTPRIO= is not CPUSchedulingPriority=$prio"; bad=1; }
  wanted=$(grep -l "^Wants=.*\b$name\b" $targets | wc -l)
  [ "$wanted" -eq 1 ] || { echo "FAIL: $name: wanted by $wanted role targets, expected 1"; bad=1; }
  bin=$(echo "$exec_line" | sed 's/^ExecStart=\([^ ]*\).*/\1/')
  [ -x "$root$bin" ] || { echo "FAIL: $name: $bin is not installed"; bad=1; }
done
rec=$(echo "$units" | grep '/dock-recorder.service$')
grep -qx 'StateDirectory=dock' "$rec" || { echo "FAIL: dock-recorder.service: no StateDirectory=dock"; bad=1; }
grep -q '^ExecStart=.* --runs /var/lib/dock/' "$rec" || { echo "FAIL: dock-recorder.service: --runs is not under /var/lib/dock"; bad=1; }
for t in $targets; do
  for w in $(sed -n 's/^Wants=//p' "$t"); do
    echo "$units" | grep -q "/$w\$" || { echo "FAIL: $(basename "$t") wants $w, not installed"; bad=1; }
  done
done
sysusers=$(find "$root" -path '*/sysusers.d/impact-docking.conf')
[ -n "$sysusers" ] || { echo "FAIL: no sysusers.d/impact-docking.conf"; bad=1; }
for u in $units; do
  role=$(basename "$u" .service)
  grep -Eq "^u $role " "$sysusers" 2>/dev/null || { echo "FAIL: sysusers.d/impact-docking.conf does not create $role"; bad=1; }
done
[ "$(grep -c '^u ' "$sysusers" 2>/dev/null)" -eq "$n" ] || { echo "FAIL: sysusers.d/impact-docking.conf: not one user per unit"; bad=1; }
[ $bad -eq 0 ] || exit 1
echo "ok: every unit verified; clean stop is success, notify with a watchdog, a user per role, secured, priority from the unit, no memory lock, the recorder's state directory, no rejoin claimed, one role target each"
