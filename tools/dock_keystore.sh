#!/bin/sh
# dock-keystore (issue 11, item 5): the DDS Security material of a docking deployment, made as a
# deployment tool, not a test generator. The CA lives in a folder of its own, kept offline and
# never installed on a host; a keystore holds one folder per role (an enclave, as SROS2 calls
# it), each complete in itself and naming its files relative to its own folder, so a keystore
# can be moved or copied to its host. docs/security.md says how to use it, docs/decisions.md why.
#
# It is also a library: deploy/security/make-test-pki.sh sources it (DOCK_KEYSTORE_LIB=1) for
# the test set-ups, so the openssl logic exists once.
set -eu

ks_prog=dock-keystore

ks_usage() {
  cat <<'EOF'
Usage: dock-keystore init-ca [OPTION]... CA_DIR
  or:  dock-keystore host [OPTION]... CA_DIR KEYSTORE_DIR (ROLE... | --host HOST | --all)
  or:  dock-keystore own KEYSTORE_DIR [ROLE...]
  or:  dock-keystore check [--warn-days N] KEYSTORE_DIR [ROLE...]
The DDS Security material of the docking stack: a certificate authority kept apart, and one
keystore per host with one folder per role (its identity, its signed grant, the signed governance,
the CA certificates and its Cyclone DDS config).

  init-ca CA_DIR    make the identity CA and the permissions CA (EC P-256) in CA_DIR, a new
                    folder of mode 0700 (an existing CA is never overwritten). Keep it offline:
                    it is never copied to a host, and never inside a keystore.
  host CA_DIR KEYSTORE_DIR ROLE...
                    make or renew the material of these roles in KEYSTORE_DIR/ROLE/: a new key
                    and certificate, the grant of grants.txt signed, the governance signed, the
                    two CA certificates, and cyclonedds.xml: the role's avionics host config (its
                    network, lease and address settings) plus <Security>, naming its files as
                    ${DOCK_ROLE_DIR}/FILE (the docking programs set DOCK_ROLE_DIR to the folder
                    of the config they are given). Every role is made before any is replaced; the
                    other roles' folders are not touched.
      --host HOST   the roles of avionics host HOST (gnc, chaser, target, sim: avionics/roles.txt)
      --all         every role of grants.txt
  own KEYSTORE_DIR [ROLE...]
                    on the host, as root: hand each role's folder (default every role there) to
                    the system user of the same name, the user its unit runs as
                    (sysusers.d/impact-docking.conf): the folder and its files owned by ROLE:ROLE,
                    the folder 0700, the key 0600; the keystore folder stays root's. No role's user
                    can read another's key. A role with no such user (dock-console: no unit) keeps
                    its owner, and is named. A renewal by 'host' keeps a folder's owner.
  check KEYSTORE_DIR [ROLE...]
                    check each role's folder as its node will use it (default every role there):
                    chains, signatures, subjects, validity by this host's clock, key modes, the
                    config's file references, no private key but the roles' own, nothing group- or
                    world-writable, every file root's, the keystore owner's or (in ROLE/) ROLE's,
                    and, where a system user ROLE exists, its key readable by that user; exit 1
                    if any fails, one line per role.

Options of init-ca:
  --org NAME        organisation in every subject (default "Impact Docking")
  --country CC      country in every subject (default NL)
  --days N          validity of the CA certificates in days (default 3650)
  --backdate S      the CA certificates are valid from S seconds before now (default 86400)
Options of host:
  --days N          validity of the certificates and grants in days (default 365)
  --backdate S      certificates and grants valid from S seconds before now (default 86400): a
                    host whose clock is up to S seconds behind this machine's accepts them
  --grant-seconds S the grants end S seconds from now (a short mission window; default: --days)
  --base FILE       every role's network settings from the Cyclone config FILE instead of its
                    avionics host's (e.g. cyclonedds-loopback.xml to try the stack on one machine)
  --loopback        --base with the installed loopback-only config
  --grants FILE     the least-privilege policy (default security/grants.txt of the data folder)
  --lib-dir DIR     name the security plugins by their paths in DIR (default: by their names,
                    which Debian's libddsc finds on every architecture)
  --data DIR        the data folder (default: share/impact_docking beside this program)
Options of check:
  --warn-days N     also fail a certificate or grant that ends within N days (default 0)

  --help            print this help and exit
  --version         print the version and the git revision, and exit

Exit status: 0 done, 1 a failure (one line says what), 2 bad input (the line names it).
The clocks: a node refuses to start (exit 2) while its certificate or grant is not valid yet by
its host's clock; every host's clock must be later than the validity start of every certificate
it is shown, so issue with --backdate larger than any host may lag (docs/security.md).
EOF
}

ks_die() { echo "$ks_prog: $*" >&2; exit 1; }
ks_bad() { echo "$ks_prog: $*" >&2; exit 2; }

ks_self_dir=$(cd "$(dirname "$0")" && pwd)

ks_version() {
  if [ -x "$ks_self_dir/dock-launch" ]; then
    "$ks_self_dir/dock-launch" --version | sed "s/^dock-launch/$ks_prog/"
  else
    echo "$ks_prog (version unknown: no dock-launch beside it)"
  fi
}

# ---- the data: governance, grants, the network configs, which host runs which role

ks_data="" # --data DIR, or found beside the program
ks_find_data() {
  [ -n "$ks_data" ] || for d in "$ks_self_dir/../share/impact_docking" "$ks_self_dir/../share" "$ks_self_dir/../deploy"; do
    [ -r "$d/security/grants.txt" ] && { ks_data=$(cd "$d" && pwd); break; }
  done
  [ -n "$ks_data" ] && [ -r "$ks_data/security/grants.txt" ] && [ -r "$ks_data/security/governance.xml" ] ||
    ks_bad "no data folder with security/grants.txt and security/governance.xml${ks_data:+ in $ks_data} (--data DIR)"
}

ks_grants="" # the policy (--grants FILE)
ks_roles_of_grants() { sed 's/#.*//' "$ks_grants" | awk 'NF { print $1 }' | awk '!seen[$0]++' | tr '\n' ' '; }
ks_topics_of() { # ROLE publish|subscribe
  sed 's/#.*//' "$ks_grants" | awk -v c="$1" -v d="$2" '$1 == c && $2 == d { for (i = 3; i <= NF; i++) printf "%s ", $i }'
}
# avionics/roles.txt: ROLE HOST (its unit starts it with avionics/cyclonedds-HOST.xml)
ks_host_of() { sed 's/#.*//' "$ks_data/avionics/roles.txt" 2>/dev/null | awk -v r="$1" '$1 == r { print $2; exit }'; }
ks_roles_of_host() { sed 's/#.*//' "$ks_data/avionics/roles.txt" 2>/dev/null | awk -v h="$1" '$2 == h { printf "%s ", $1 }'; }

# ---- small helpers

ks_now() { date -u +%s; }
ks_asn1_time() { date -u -d "@$1" +%Y%m%d%H%M%SZ; }  # openssl ca -startdate/-enddate
ks_xml_time() { date -u -d "@$1" +%Y-%m-%dT%H:%M:%S; } # a grant's <validity>
ks_uint() { # NAME VALUE: a whole number of at least 1
  case $2 in '' | *[!0-9]* | 0*) ks_bad "$1 '$2': expected a whole number of at least 1" ;; esac
}
ks_uint0() { # NAME VALUE: a whole number, 0 allowed
  case $2 in '' | *[!0-9]*) ks_bad "$1 '$2': expected a whole number" ;; esac
}
# the absolute form of a path that may not exist yet
ks_abs() { realpath -m -- "$1"; }
# is $1 the folder $2 or inside it?
ks_inside() { case "$1/" in "$2"/*) return 0 ;; esac; return 1; }

ks_log="" # openssl's output of this run (in the work folder)
ks_ossl() {
  openssl "$@" >>"$ks_log" 2>&1 || { echo "$ks_prog: openssl $1 failed:" >&2; tail -n 5 "$ks_log" >&2; exit 1; }
}
ks_ec_key() { # FILE: a new EC P-256 private key, mode 0600
  (umask 077 && openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" >>"$ks_log" 2>&1) ||
    { echo "$ks_prog: openssl genpkey failed:" >&2; tail -n 5 "$ks_log" >&2; exit 1; }
}

# ---- the CA folder

# The openssl ca configuration: the database (index.txt, serial: a record of every certificate
# issued, and the serials) is in the CA folder, found through KS_CA_DIR, so the folder may move.
ks_ca_cnf() {
  cat <<'EOF'
# openssl ca configuration of a docking CA (made by dock-keystore init-ca; KS_CA_DIR is this folder)
[ca]
default_ca = dock
[dock]
database = $ENV::KS_CA_DIR/issued/index.txt
new_certs_dir = $ENV::KS_CA_DIR/issued
serial = $ENV::KS_CA_DIR/issued/serial
default_md = sha256
policy = any
unique_subject = no
email_in_dn = no
[any]
commonName = supplied
# the CAs carry digitalSignature: OpenSSL refuses an S/MIME signature by a CA without it, and
# the permissions CA signs the documents itself
[ca_ext]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[leaf_ext]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
EOF
}

ks_ca_org="" ks_ca_country=""
ks_read_ca() { # CA_DIR: check it is a CA of init-ca, usable by its owner alone
  for f in ca.conf openssl.cnf identity_ca.pem identity_ca_key.pem permissions_ca.pem permissions_ca_key.pem issued/index.txt; do
    [ -r "$1/$f" ] || ks_bad "$1: not a CA made by '$ks_prog init-ca' (no $f)"
  done
  mode=$(stat -c %a "$1")
  case $mode in 700 | 500) ;; *) ks_bad "$1: the CA folder has mode $mode: its keys must be its owner's alone (chmod 700 $1)" ;; esac
  ks_ca_org=$(sed -n 's/^org=//p' "$1/ca.conf")
  ks_ca_country=$(sed -n 's/^country=//p' "$1/ca.conf")
  [ -n "$ks_ca_org" ] && [ -n "$ks_ca_country" ] || ks_bad "$1/ca.conf: no org= or country="
}

# ks_make_ca DIR ORG COUNTRY NAME START END: a self-signed CA certificate DIR/NAME.pem and its
# key DIR/NAME_key.pem (DIR holds openssl.cnf and issued/)
ks_make_ca() {
  ks_ec_key "$1/$4_key.pem"
  case $4 in identity_ca) cn="$2 Identity CA" ;; permissions_ca) cn="$2 Permissions CA" ;; *) cn="$2 $4" ;; esac
  ks_ossl req -new -key "$1/$4_key.pem" -subj "/C=$3/O=$2/CN=$cn" -out "$1/$4.csr"
  KS_CA_DIR=$1 ks_ossl ca -batch -config "$1/openssl.cnf" -selfsign -keyfile "$1/$4_key.pem" -in "$1/$4.csr" \
    -startdate "$(ks_asn1_time "$5")" -enddate "$(ks_asn1_time "$6")" -extensions ca_ext -notext -preserveDN -out "$1/$4.pem"
  rm -f "$1/$4.csr"
}

# ks_new_ca_dir DIR ORG COUNTRY START END: DIR (new) becomes a CA folder with both CAs
ks_new_ca_dir() {
  mkdir -p "$1/issued"
  chmod 700 "$1"
  ks_ca_cnf >"$1/openssl.cnf"
  : >"$1/issued/index.txt"
  echo 1000 >"$1/issued/serial"
  printf 'org=%s\ncountry=%s\n' "$2" "$3" >"$1/ca.conf"
  ks_make_ca "$1" "$2" "$3" identity_ca "$4" "$5"
  ks_make_ca "$1" "$2" "$3" permissions_ca "$4" "$5"
}

# ks_issue CA_DIR CA_NAME KEY SUBJECT START END OUT: the certificate of KEY for SUBJECT, signed by
# the CA CA_NAME of CA_DIR, valid from START to END (seconds since the epoch), into OUT
ks_issue() {
  ks_ossl req -new -key "$3" -subj "$4" -out "$7.csr"
  KS_CA_DIR=$1 ks_ossl ca -batch -config "$1/openssl.cnf" -cert "$1/$2.pem" -keyfile "$1/$2_key.pem" -in "$7.csr" \
    -startdate "$(ks_asn1_time "$5")" -enddate "$(ks_asn1_time "$6")" -extensions leaf_ext -notext -preserveDN -out "$7"
  rm -f "$7.csr"
}

# ks_sign CA_DIR IN OUT: the S/MIME (text) copy of IN signed by the permissions CA
ks_sign() {
  ks_ossl smime -sign -text -in "$2" -out "$3" -signer "$1/permissions_ca.pem" -inkey "$1/permissions_ca_key.pem"
}

# ---- a role's folder

ks_subject() { echo "/C=$ks_ca_country/O=$ks_ca_org/CN=$1"; }           # openssl -subj
ks_subject_name() { echo "CN=$1,O=$ks_ca_org,C=$ks_ca_country"; }       # a grant's <subject_name>

ks_topics_xml() {
  set -f # a topic may be the wildcard *
  for t in $1; do printf '              <topic>%s</topic>\n' "$t"; done
  set +f
}

# ks_permissions_xml ROLE NOT_BEFORE NOT_AFTER: the role's grant (grants.txt), everything else denied
ks_permissions_xml() {
  pub=$(ks_topics_of "$1" publish)
  sub=$(ks_topics_of "$1" subscribe)
  # every endpoint of docking N is in partition docking-N (dds/dock_qos.h); a grant without
  # <partitions> allows only the default partition (DDS Security 1.1, 9.4.1.3)
  parts='          <partitions><partition>docking-*</partition></partitions>'
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Permissions of $1 (made by dock-keystore). Everything not allowed here is denied. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>$(ks_subject_name "$1")</subject_name>
      <validity>
        <not_before>$(ks_xml_time "$2")</not_before>
        <not_after>$(ks_xml_time "$3")</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>230</max></id_range>
        </domains>
EOF
  [ -z "$pub" ] || printf '        <publish>\n          <topics>\n%s\n          </topics>\n%s\n        </publish>\n' "$(ks_topics_xml "$pub")" "$parts"
  [ -z "$sub" ] || printf '        <subscribe>\n          <topics>\n%s\n          </topics>\n%s\n        </subscribe>\n' "$(ks_topics_xml "$sub")" "$parts"
  cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

ks_lib_dir="" # --lib-dir DIR
ks_library() { # auth|ac|crypto: how the config names the plugin
  if [ -n "$ks_lib_dir" ]; then echo "$ks_lib_dir/libdds_security_$1.so"; else echo "dds_security_$1"; fi
}

# ks_config_xml ROLE BASE: BASE's network settings (inside its <Domain>) plus <Security>, every
# file named relative to the role's folder
ks_config_xml() {
  d='${DOCK_ROLE_DIR}'
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS config of $1 with DDS Security (made by dock-keystore host, network settings of
     $(basename "$2")). Its files are named relative to this folder, \${DOCK_ROLE_DIR}: the docking
     programs set it to the folder of the config they are given; another program must set it. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
$(sed -n '/<Domain[ >]/,/<\/Domain>/p' "$2" | sed '1d;$d')
    <Security>
      <Authentication>
        <Library path="$(ks_library auth)" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCertificate>file:$d/identity.pem</IdentityCertificate>
        <IdentityCA>file:$d/identity_ca.pem</IdentityCA>
        <PrivateKey>file:$d/identity_key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$(ks_library ac)" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$d/permissions_ca.pem</PermissionsCA>
        <Governance>file:$d/governance.p7s</Governance>
        <Permissions>file:$d/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$(ks_library crypto)" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
EOF
}

# ks_role_dir CA_DIR ROLE BASE OUT START END GRANT_END: a complete role folder OUT (new)
ks_role_dir() {
  mkdir -p "$4"
  ks_ec_key "$4/identity_key.pem"
  ks_issue "$1" identity_ca "$4/identity_key.pem" "$(ks_subject "$2")" "$5" "$6" "$4/identity.pem"
  cp "$1/identity_ca.pem" "$1/permissions_ca.pem" "$4/"
  ks_sign "$1" "$ks_data/security/governance.xml" "$4/governance.p7s"
  ks_permissions_xml "$2" "$5" "$7" >"$4/permissions.xml"
  ks_sign "$1" "$4/permissions.xml" "$4/permissions.p7s"
  ks_config_xml "$2" "$3" >"$4/cyclonedds.xml"
  chmod 644 "$4/identity.pem" "$4/identity_ca.pem" "$4/permissions_ca.pem" "$4/governance.p7s" "$4/permissions.xml" \
    "$4/permissions.p7s" "$4/cyclonedds.xml"
  chmod 755 "$4"
}

# the validity end of a certificate, in seconds since the epoch
ks_cert_end() { date -u -d "$(openssl x509 -in "$1" -noout -enddate | sed 's/^notAfter=//')" +%s; }

ks_work="" # this run's work folder (removed on exit)
ks_cleanup() { [ -z "$ks_work" ] || rm -rf "$ks_work"; }

# ---- init-ca

ks_cmd_init_ca() {
  org="Impact Docking" country=NL days=3650 backdate=86400
  # options anywhere: each is taken off the front, each operand put back at the end
  n=$# i=0
  while [ $i -lt $n ]; do
    a=$1
    shift
    i=$((i + 1))
    case $a in
      --org | --country | --days | --backdate)
        [ $i -lt $n ] || ks_bad "$a needs a value"
        v=$1
        shift
        i=$((i + 1))
        case $a in
          --org) org=$v ;;
          --country) country=$v ;;
          --days) ks_uint --days "$v"; days=$v ;;
          --backdate) ks_uint0 --backdate "$v"; backdate=$v ;;
        esac ;;
      -*) ks_bad "init-ca: unknown option '$a' (see --help)" ;;
      *) set -- "$@" "$a" ;;
    esac
  done
  [ $# -eq 1 ] || ks_bad "usage: $ks_prog init-ca [--org NAME] [--country CC] [--days N] [--backdate S] CA_DIR"
  # the subjects are written into DNs and grants as they are: no separators in them
  printf '%s' "$org" | grep -Eq '^[A-Za-z0-9][A-Za-z0-9 ._-]*$' || ks_bad "--org '$org': letters, digits, space, '.', '_' and '-' only"
  printf '%s' "$country" | grep -Eq '^[A-Z]{2}$' || ks_bad "--country '$country': two capital letters"
  ca=$(ks_abs "$1")
  if [ -e "$ca" ]; then
    [ -d "$ca" ] || ks_bad "$1: exists and is not a folder"
    [ -z "$(ls -A "$ca")" ] || ks_bad "$1: exists and is not empty: a CA is never overwritten (renew hosts with '$ks_prog host')"
  fi
  parent=$(dirname "$ca")
  mkdir -p "$parent" || ks_die "$parent: cannot create it"
  # made beside, then renamed into place: never a half-made CA under its name
  ks_work=$(mktemp -d "$parent/.dock-ca.XXXXXX") || ks_die "$parent: cannot make a work folder"
  trap ks_cleanup EXIT
  ks_log="$ks_work/openssl.log"
  now=$(ks_now)
  ks_new_ca_dir "$ks_work/ca" "$org" "$country" $((now - backdate)) $((now + days * 86400))
  rm -f "$ks_work/ca/issued/"*.old
  [ ! -d "$ca" ] || rmdir "$ca" || ks_die "$1: cannot replace the empty folder"
  mv "$ks_work/ca" "$ca" || ks_die "$1: cannot move the CA into place"
  ks_cleanup
  ks_work=""
  echo "$ks_prog: made the CA in $ca (mode 0700: keep it offline, never on a host or in a keystore)"
}

# ---- host

ks_cmd_host() {
  days=365 backdate=86400 grant_seconds="" base="" host="" all=0
  ks_grants=""
  n=$# i=0
  while [ $i -lt $n ]; do
    a=$1
    shift
    i=$((i + 1))
    case $a in
      --loopback) base=loopback ;;
      --all) all=1 ;;
      --days | --backdate | --grant-seconds | --base | --grants | --lib-dir | --data | --host)
        [ $i -lt $n ] || ks_bad "$a needs a value"
        v=$1
        shift
        i=$((i + 1))
        case $a in
          --days) ks_uint --days "$v"; days=$v ;;
          --backdate) ks_uint0 --backdate "$v"; backdate=$v ;;
          --grant-seconds) ks_uint --grant-seconds "$v"; grant_seconds=$v ;;
          --base) base=$(ks_abs "$v") ;;
          --grants) ks_grants=$(ks_abs "$v") ;;
          --lib-dir) ks_lib_dir=$(ks_abs "$v") ;;
          --data) ks_data=$(ks_abs "$v") ;;
          --host) host=$v ;;
        esac ;;
      -*) ks_bad "host: unknown option '$a' (see --help)" ;;
      *) set -- "$@" "$a" ;;
    esac
  done
  [ $# -ge 2 ] || ks_bad "usage: $ks_prog host [OPTION]... CA_DIR KEYSTORE_DIR (ROLE... | --host HOST | --all)"
  ca_arg=$1 ks_arg=$2
  shift 2
  ks_find_data
  [ -n "$ks_grants" ] || ks_grants="$ks_data/security/grants.txt"
  [ -r "$ks_grants" ] || ks_bad "--grants $ks_grants: cannot read it"
  [ "$base" != loopback ] || base="$ks_data/cyclonedds-loopback.xml"
  if [ -n "$base" ]; then
    [ -r "$base" ] || ks_bad "--base $base: cannot read it"
    grep -q "<Security" "$base" && ks_bad "--base $base: already has a <Security> section"
  fi
  known=$(ks_roles_of_grants)
  # which roles: named, a host's, or all; never two ways at once
  n_ways=$(( ($# > 0) + (${#host} > 0) + all ))
  [ $n_ways -eq 1 ] || ks_bad "host: name the roles, or --host HOST, or --all (one of them)"
  roles=$*
  if [ -n "$host" ]; then
    roles=$(ks_roles_of_host "$host")
    [ -n "$roles" ] || ks_bad "--host $host: no role runs on it ($ks_data/avionics/roles.txt)"
  fi
  [ $all -eq 0 ] || roles=$known
  for r in $roles; do
    case " $known " in *" $r "*) ;; *) ks_bad "$r: not a role of $ks_grants (roles: $known)" ;; esac
    if [ -z "$base" ]; then
      h=$(ks_host_of "$r")
      [ -n "$h" ] && [ -r "$ks_data/avionics/cyclonedds-$h.xml" ] ||
        ks_bad "$r: no avionics host config for it ($ks_data/avionics/roles.txt, cyclonedds-HOST.xml; or --base FILE)"
    fi
  done
  ca=$(ks_abs "$ca_arg")
  ks_read_ca "$ca"
  ksd=$(ks_abs "$ks_arg")
  # the CA is kept apart: never inside a keystore (which goes to a host), nor a keystore in it
  if ks_inside "$ksd" "$ca" || ks_inside "$ca" "$ksd"; then
    ks_bad "$ks_arg and $ca_arg: the keystore and the CA must be apart (neither inside the other): a keystore goes to a host, the CA never"
  fi
  mkdir -p "$ksd" || ks_die "$ks_arg: cannot create it"
  ks_work=$(mktemp -d "$ksd/.dock-keystore.XXXXXX") || ks_die "$ks_arg: cannot make a work folder in it"
  trap ks_cleanup EXIT
  ks_log="$ks_work/openssl.log"
  now=$(ks_now)
  start=$((now - backdate))
  end=$((now + days * 86400))
  ca_end=$(ks_cert_end "$ca/identity_ca.pem")
  if [ "$end" -gt "$ca_end" ]; then
    echo "$ks_prog: warning: the identity CA ends at $(date -u -d "@$ca_end" '+%Y-%m-%d %H:%M:%S UTC'): the certificates end then, not in $days days" >&2
    end=$ca_end
  fi
  grant_end=$end
  [ -z "$grant_seconds" ] || grant_end=$((now + grant_seconds))
  # every role made first; then each swapped in: a failure replaces nothing
  for r in $roles; do
    b=$base
    [ -n "$b" ] || b="$ks_data/avionics/cyclonedds-$(ks_host_of "$r").xml"
    ks_role_dir "$ca" "$r" "$b" "$ks_work/new/$r" "$start" "$end" "$grant_end"
  done
  mkdir -p "$ks_work/old"
  for r in $roles; do
    # a renewed folder keeps its owner and mode (dock-keystore own: the role's user, 0700)
    if [ -e "$ksd/$r" ]; then
      own=$(stat -c %u:%g "$ksd/$r") mode=$(stat -c %a "$ksd/$r")
      [ "$own" = "$(id -u):$(id -g)" ] || chown -R "$own" "$ks_work/new/$r" || ks_die "$ksd/$r: cannot give the new material to $own"
      chmod "$mode" "$ks_work/new/$r"
      mv "$ksd/$r" "$ks_work/old/$r" || ks_die "$ksd/$r: cannot move the old material aside"
    fi
    mv "$ks_work/new/$r" "$ksd/$r" || ks_die "$ksd/$r: cannot move the new material into place"
  done
  ks_cleanup
  ks_work=""
  echo "$ks_prog: made $(echo $roles | wc -w) role(s) in $ksd: $(echo $roles) (valid $(date -u -d "@$start" '+%Y-%m-%d %H:%M') to $(date -u -d "@$end" '+%Y-%m-%d %H:%M') UTC)"
}

# ---- check

# ks_check_role DIR NOW WARN_S: prints nothing and returns 0, or prints why and returns 1
ks_check_role() {
  d=$1
  for f in cyclonedds.xml identity.pem identity_key.pem identity_ca.pem permissions_ca.pem governance.p7s permissions.p7s; do
    [ -r "$d/$f" ] || { echo "no readable $f"; return 1; }
  done
  mode=$(stat -c %a "$d/identity_key.pem")
  case $mode in 600 | 400) ;; *) echo "identity_key.pem has mode $mode: readable by others (chmod 600)"; return 1 ;; esac
  # where the role's system user exists (its unit runs as it), the key must be that user's
  u=$(ks_uid_of "$(basename "$d")")
  if [ -n "$u" ] && [ "$(stat -c %u "$d/identity_key.pem")" != "$u" ]; then
    echo "identity_key.pem belongs to uid $(stat -c %u "$d/identity_key.pem"), not to $(basename "$d") (uid $u), the user its unit runs as: $ks_prog own $(dirname "$d") $(basename "$d")"
    return 1
  fi
  err=$(openssl verify -CAfile "$d/identity_ca.pem" "$d/identity.pem" 2>&1) ||
    { echo "identity.pem does not verify against identity_ca.pem: $(echo "$err" | grep -i error | head -n 1)"; return 1; }
  for doc in governance permissions; do
    openssl smime -verify -in "$d/$doc.p7s" -CAfile "$d/permissions_ca.pem" -out /dev/null >/dev/null 2>&1 ||
      { echo "$doc.p7s is not signed by permissions_ca.pem"; return 1; }
  done
  # the key is the certificate's: a CA key under this name would be refused by the handshake
  [ "$(openssl pkey -in "$d/identity_key.pem" -pubout 2>/dev/null)" = "$(openssl x509 -in "$d/identity.pem" -noout -pubkey 2>/dev/null)" ] ||
    { echo "identity_key.pem is not the key of identity.pem"; return 1; }
  subj=$(openssl x509 -in "$d/identity.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  grant=$(openssl smime -verify -in "$d/permissions.p7s" -CAfile "$d/permissions_ca.pem" 2>/dev/null | tr -d '\r')
  gsubj=$(printf '%s\n' "$grant" | sed -n 's|.*<subject_name>\(.*\)</subject_name>.*|\1|p' | head -n 1)
  [ "$subj" = "$gsubj" ] || { echo "the grant is for '$gsubj', the certificate for '$subj'"; return 1; }
  # validity by this host's clock: the certificate, its CA and the grant
  for c in identity.pem identity_ca.pem permissions_ca.pem; do
    from=$(date -u -d "$(openssl x509 -in "$d/$c" -noout -startdate | sed 's/^notBefore=//')" +%s)
    to=$(ks_cert_end "$d/$c")
    [ "$from" -le "$2" ] || { echo "$c is valid only from $(date -u -d "@$from" '+%Y-%m-%d %H:%M:%S UTC'); this host's clock says $(date -u -d "@$2" '+%Y-%m-%d %H:%M:%S UTC')"; return 1; }
    [ "$to" -gt $(($2 + $3)) ] || { echo "$c ends at $(date -u -d "@$to" '+%Y-%m-%d %H:%M:%S UTC')"; return 1; }
  done
  gfrom=$(printf '%s\n' "$grant" | sed -n 's|.*<not_before>\(.*\)</not_before>.*|\1|p' | head -n 1)
  gto=$(printf '%s\n' "$grant" | sed -n 's|.*<not_after>\(.*\)</not_after>.*|\1|p' | head -n 1)
  [ -n "$gfrom" ] && [ -n "$gto" ] || { echo "the grant has no <validity>"; return 1; }
  [ "$(date -u -d "$gfrom" +%s)" -le "$2" ] || { echo "the grant is valid only from $gfrom UTC"; return 1; }
  [ "$(date -u -d "$gto" +%s)" -gt $(($2 + $3)) ] || { echo "the grant ends at $gto UTC"; return 1; }
  # the config names its files in its own folder, and they are there
  refs=$(sed -n 's|.*>file:\([^<]*\)<.*|\1|p' "$d/cyclonedds.xml")
  [ "$(echo "$refs" | wc -w)" -eq 6 ] || { echo "cyclonedds.xml names $(echo "$refs" | wc -w) files, expected 6"; return 1; }
  for f in $refs; do
    case $f in
      '${DOCK_ROLE_DIR}'/*) [ -r "$d/${f#*/}" ] || { echo "cyclonedds.xml names $f: not in the folder"; return 1; } ;;
      *) echo "cyclonedds.xml names $f, not relative to its folder (\${DOCK_ROLE_DIR}/...): it breaks when the keystore moves"; return 1 ;;
    esac
  done
  return 0
}

# the uid of the system user named $1, or nothing
ks_uid_of() { getent passwd "$1" 2>/dev/null | cut -d: -f3; }

# ks_check_modes DIR: the folder and everything in it is neither group- nor world-writable and
# belongs to root, to the keystore's own owner, or, inside a role's folder ROLE/, to the system
# user ROLE (dock-keystore own); prints each breach, returns 1 if there is one
ks_check_modes() {
  owner=$(stat -c %u "$1")
  breaches=$(find "$1" -mindepth 1 -maxdepth 1 -type d -printf '%f\n' | while read -r r; do
    u=$(ks_uid_of "$r")
    find "$1/$r" \( -type d -o -type f \) \( -perm /022 -o \( ! -uid 0 ! -uid "$owner" ! -uid "${u:-0}" \) \) \
      -printf '%p (mode %m, owner %u)\n' 2>/dev/null
  done
  { find "$1" -maxdepth 0; find "$1" -mindepth 1 -maxdepth 1 -type f; } | while read -r f; do
    find "$f" -maxdepth 0 \( -perm /022 -o \( ! -uid 0 ! -uid "$owner" \) \) -printf '%p (mode %m, owner %u)\n' 2>/dev/null
  done)
  [ -z "$breaches" ] && return 0
  echo "$breaches" | sed 's/^/writable by others or not ours: /'
  return 1
}

ks_cmd_check() {
  warn_days=0
  n=$# i=0
  while [ $i -lt $n ]; do
    a=$1
    shift
    i=$((i + 1))
    case $a in
      --warn-days)
        [ $i -lt $n ] || ks_bad "$a needs a value"
        ks_uint0 --warn-days "$1"
        warn_days=$1
        shift
        i=$((i + 1)) ;;
      -*) ks_bad "check: unknown option '$a' (see --help)" ;;
      *) set -- "$@" "$a" ;;
    esac
  done
  [ $# -ge 1 ] || ks_bad "usage: $ks_prog check [--warn-days N] KEYSTORE_DIR [ROLE...]"
  ksd=$1
  shift
  [ -d "$ksd" ] || ks_bad "$ksd: no such folder"
  roles=$*
  [ -n "$roles" ] || roles=$(for c in "$ksd"/*/cyclonedds.xml; do [ -f "$c" ] && basename "$(dirname "$c")"; done | tr '\n' ' ')
  [ -n "$roles" ] || ks_bad "$ksd: no role folder (ROLE/cyclonedds.xml) in it"
  bad=0
  # a keystore anyone else may write to is not a keystore: a swapped certificate or grant
  ks_check_modes "$ksd" || bad=1
  # no private key in the keystore but the roles' own: a CA key must never reach a host
  keys=$(grep -rlE -- "-----BEGIN ([A-Z]+ )?PRIVATE KEY-----" "$ksd" 2>/dev/null | grep -v '/identity_key\.pem$' || true)
  if [ -n "$keys" ]; then
    echo "$ksd: private keys that are no role's own: $(echo $keys)"
    bad=1
  fi
  now=$(ks_now)
  for r in $roles; do
    if why=$(ks_check_role "$ksd/$r" "$now" $((warn_days * 86400))); then
      echo "$r: ok (identity until $(openssl x509 -in "$ksd/$r/identity.pem" -noout -enddate | sed 's/^notAfter=//'))"
    else
      echo "$r: FAIL: $why"
      bad=1
    fi
  done
  return $bad
}

# ---- own

ks_cmd_own() {
  case ${1:-} in -*) ks_bad "own: unknown option '$1' (see --help)" ;; esac
  [ $# -ge 1 ] || ks_bad "usage: $ks_prog own KEYSTORE_DIR [ROLE...]"
  ksd=$1
  shift
  [ -d "$ksd" ] || ks_bad "$ksd: no such folder"
  [ "$(id -u)" = 0 ] || ks_die "own: only root can give the role folders to their users"
  roles=$*
  [ -n "$roles" ] || roles=$(for c in "$ksd"/*/cyclonedds.xml; do [ -f "$c" ] && basename "$(dirname "$c")"; done | tr '\n' ' ')
  [ -n "$roles" ] || ks_bad "$ksd: no role folder (ROLE/cyclonedds.xml) in it"
  given="" kept=""
  for r in $roles; do
    [ -f "$ksd/$r/identity_key.pem" ] || ks_bad "$r: no role folder $ksd/$r"
    if [ -z "$(ks_uid_of "$r")" ]; then
      kept="$kept $r"
      continue
    fi
    # the folder closed first, then handed over: never a moment where another user can read it
    chmod 700 "$ksd/$r" && chmod 600 "$ksd/$r/identity_key.pem" && chown -R "$r:$(id -gn "$r")" "$ksd/$r" ||
      ks_die "$ksd/$r: cannot give it to $r"
    given="$given $r"
  done
  chown root:root "$ksd" && chmod 755 "$ksd" || ks_die "$ksd: cannot keep it root's"
  echo "$ks_prog: ${given:+each its own user's (0700, key 0600):$given}${given:+${kept:+; }}${kept:+no system user of that name, owner kept:$kept}"
}

# ---- main

ks_main() {
  # the tool's own umask, whatever the caller's: nothing it makes is writable by group or others
  # (private keys are made 0600 with umask 077 of their own)
  umask 022
  # --opt=value is --opt value, as every program of the project takes it
  n=$#
  for a in "$@"; do
    case $a in --*=*) set -- "$@" "${a%%=*}" "${a#*=}" ;; *) set -- "$@" "$a" ;; esac
  done
  shift "$n"
  [ $# -ge 1 ] || { ks_usage >&2; exit 2; }
  for a in "$@"; do
    case $a in
      --help) ks_usage; exit 0 ;;
      --version) ks_version; exit 0 ;;
    esac
  done
  command -v openssl >/dev/null || ks_die "openssl is not installed"
  cmd=$1
  shift
  case $cmd in
    init-ca) ks_cmd_init_ca "$@" ;;
    host) ks_cmd_host "$@" ;;
    own) ks_cmd_own "$@" ;;
    check) ks_cmd_check "$@" ;;
    *) ks_bad "unknown command '$cmd' (init-ca, host, own, check; see --help)" ;;
  esac
}

[ -n "${DOCK_KEYSTORE_LIB:-}" ] || ks_main "$@"
