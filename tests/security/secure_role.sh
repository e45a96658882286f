#!/bin/sh
# Run a docking component with its own DDS Security identity, in a dock-launch role.
#
# dock-launch gives every child the same --dds-config; with security each component needs its
# own (its identity, its permissions). The test makes one symbolic link per role to this script,
# named after the role (dock-plant, ...), and runs `dock-launch --replace dock-plant=LINK ...`;
# this script swaps the launcher's --dds-config for $DOCK_SEC_DIR/<role>/cyclonedds.xml and
# runs $DOCK_REAL_BIN/<role> (or $DOCK_ROLE_PROGRAM_<role with _>, to put an impostor in a role,
# e.g. DOCK_ROLE_PROGRAM_dock_impedance=.../dock-bad-commander and DOCK_ROLE_IDENTITY_dock_impedance=dock-console).
set -eu
role=$(basename "$0")
var=$(echo "$role" | tr '-' '_')
eval "prog=\${DOCK_ROLE_PROGRAM_$var:-$DOCK_REAL_BIN/$role}"
eval "ident=\${DOCK_ROLE_IDENTITY_$var:-$role}"
cfg="$DOCK_SEC_DIR/$ident/cyclonedds.xml"
[ -r "$cfg" ] || { echo "secure_role.sh: $cfg: no such security config" >&2; exit 1; }
n=$#
i=0
skip=0
for a in "$@"; do
  i=$((i + 1))
  if [ $skip -eq 1 ]; then set -- "$@" "$cfg"; skip=0
  elif [ "$a" = "--dds-config" ]; then set -- "$@" "$a"; skip=1
  else set -- "$@" "$a"; fi
done
shift "$n"
exec "$prog" "$@"
