#!/bin/sh
# Make a complete DDS Security set-up for the docking stack, for tests and for trying it out:
# a test identity CA and a test permissions CA (EC P-256), one identity per component, the
# signed governance document and one signed, least-privilege permissions document per
# component, and one Cyclone DDS configuration per component (loopback-only, or the avionics
# network with --avionics).
#
# Usage: make-test-pki.sh [--avionics | --hosts | --base FILE] [--lib-dir DIR] [--days N] [--grant-seconds S]
#                         [--grants FILE] [--refused COMPONENT] OUT_DIR
#   --base FILE  take the network settings (everything inside <Domain>) of each config from the
#                Cyclone XML FILE (default deploy/cyclonedds-loopback.xml); --avionics is
#                --base deploy/cyclonedds-avionics.xml
#   --hosts      each component's network settings from the role config of its avionics host,
#                deploy/avionics/cyclonedds-HOST.xml, HOST the one its systemd unit
#                (deploy/avionics/systemd/COMPONENT.service.in) starts it with; dock-console on the
#                sim host. The configs bind to DOCK_IFADDR and list the DOCK_PEER_* as the units'.
#   --grants FILE  the policy (default grants.txt beside this script)
#   --refused COMPONENT  also make identities of COMPONENT that its peers must refuse, each in
#                OUT_DIR/refused/KIND/ with its certificate, key, permissions and cyclonedds.xml:
#                  expired       the identity CA's certificate, valid only until yesterday
#                  foreign-ca    the right subject, signed by another CA with the identity CA's
#                                very name; the config trusts the real identity CA
#                  rogue-ca      the same certificate, and the config trusts that other CA (an
#                                insider with its own trust anchor: it starts, its peers refuse it)
#                  wrong-subject a valid certificate of the identity CA for CN=dock-impostor, with
#                                COMPONENT's genuine signed grant (a copied grant)
#
# OUT_DIR receives (it is created; an existing set is replaced):
#   identity_ca.pem, permissions_ca.pem        the two CA certificates (public)
#   governance.xml, governance.p7s            the domain rules, and the CA-signed copy the nodes load
#   private/                                  the CA keys (mode 0700): never commit, never ship
#   <component>/identity.pem, identity_key.pem    the component's certificate and its private key
#   <component>/permissions.xml, permissions.p7s  its grant, and the signed copy
#   <component>/cyclonedds.xml                the Cyclone config to start it with (--dds-config)
# for every <component> of grants.txt: dock-gnc dock-impedance dock-latch-monitor dock-plant
# dock-recorder, and dock-console (a read-only monitoring console: reads everything, writes nothing).
#
# Private keys are made here, at test or set-up time, and nowhere else: the repository holds
# no key. A real deployment keeps the CA keys offline and makes each computer's key on that
# computer (docs/security.md).
set -eu

here=$(cd "$(dirname "$0")" && pwd)
base="$here/../cyclonedds-loopback.xml"
lib_dir=""
days=3650
grant_seconds="" # --grant-seconds S: grants that end S seconds from now (a test of expiry mid-run)
hosts=0
grants="$here/grants.txt"
refused=""
while [ $# -gt 1 ]; do
  case "$1" in
    --avionics) base="$here/../cyclonedds-avionics.xml"; shift ;;
    --hosts) hosts=1; shift ;;
    --grants) grants=$2; shift 2 ;;
    --refused) refused=$2; shift 2 ;;
    --base) base=$2; shift 2 ;;
    --lib-dir) lib_dir=$2; shift 2 ;;
    --days) days=$2; shift 2 ;;
    --grant-seconds) grant_seconds=$2; shift 2 ;;
    *) echo "make-test-pki.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ $# -eq 1 ] || { echo "usage: make-test-pki.sh [--avionics | --hosts | --base FILE] [--lib-dir DIR] [--days N] [--grant-seconds S] [--grants FILE] [--refused COMPONENT] OUT_DIR" >&2; exit 2; }
[ -r "$base" ] || { echo "make-test-pki.sh: $base: cannot read the base config" >&2; exit 1; }
grep -q "<Security" "$base" && { echo "make-test-pki.sh: $base already has a <Security> section" >&2; exit 1; }
out=$1
command -v openssl >/dev/null || { echo "make-test-pki.sh: openssl is not installed (scripts/packages/security.txt)" >&2; exit 1; }

# The three plugins of the Debian package (libddsc0debian keeps them in a private directory).
find_plugins() {
  for d in ${lib_dir:+"$lib_dir"} ${DOCK_DDS_SECURITY_LIB_DIR:+"$DOCK_DDS_SECURITY_LIB_DIR"} \
           /usr/lib/x86_64-linux-gnu/libddsc0debian /usr/lib/*-linux-gnu/libddsc0debian \
           /usr/lib/x86_64-linux-gnu /usr/lib/*-linux-gnu /usr/local/lib /usr/lib; do
    if [ -r "$d/libdds_security_auth.so" ] && [ -r "$d/libdds_security_ac.so" ] && [ -r "$d/libdds_security_crypto.so" ]; then
      echo "$d"
      return 0
    fi
  done
  return 1
}
plugins=$(find_plugins) || {
  echo "make-test-pki.sh: the Cyclone DDS security plugins (libdds_security_{auth,ac,crypto}.so) are not installed;" \
       "install libddsc0debian or give --lib-dir DIR" >&2
  exit 1
}

[ -r "$grants" ] || { echo "make-test-pki.sh: $grants: cannot read the grants" >&2; exit 1; }
components=$(sed 's/#.*//' "$grants" | awk 'NF { print $1 }' | awk '!seen[$0]++' | tr '\n' ' ')
if [ -n "$refused" ]; then
  echo " $components " | grep -q " $refused " || { echo "make-test-pki.sh: --refused $refused: not a component of $grants" >&2; exit 2; }
fi

# --hosts: the base config of a component is its avionics host's, the one its unit names
units="$here/../avionics/systemd"
host_base_of() { # component
  [ "$1" = dock-console ] && { echo "$here/../avionics/cyclonedds-sim.xml"; return 0; }
  # the unit template (deploy/avionics/systemd/*.service.in) names it under the installed data dir
  h=$(sed -n 's|^ExecStart=.*/avionics/\(cyclonedds-[a-z]*\.xml\).*|\1|p' "$units/$1.service.in" 2>/dev/null)
  [ -n "$h" ] && [ -r "$here/../avionics/$h" ] || {
    echo "make-test-pki.sh: --hosts: $units/$1.service.in names no readable deploy/avionics/cyclonedds-HOST.xml" >&2
    return 1
  }
  echo "$here/../avionics/$h"
}
if [ $hosts -eq 1 ]; then
  for c in $components; do host_base_of "$c" >/dev/null || exit 1; done
fi

# Least privilege: what each component may publish and subscribe to (grants.txt).
topics_of() { # component publish|subscribe
  sed 's/#.*//' "$grants" | awk -v c="$1" -v d="$2" '$1 == c && $2 == d { for (i = 3; i <= NF; i++) printf "%s ", $i }'
}
publishes() { topics_of "$1" publish; }
subscribes() { topics_of "$1" subscribe; }

org="Impact Docking Test"
subject_of() { echo "CN=$1,O=$org,C=NL"; }

rm -rf "$out"
mkdir -p "$out/private"
chmod 700 "$out/private"
out=$(cd "$out" && pwd)
log="$out/private/openssl.log"
: >"$log"
ossl() { openssl "$@" >>"$log" 2>&1 || { echo "make-test-pki.sh: openssl $1 failed:" >&2; tail -n 5 "$log" >&2; exit 1; }; }

# EC P-256 keys; the CAs are self-signed, the identities signed by the identity CA.
umask 077
ec_key() { ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1"; }
cat >"$out/private/ca.ext" <<EOF
[ca]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[leaf]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
EOF
make_ca() { # name CN
  ec_key "$out/private/$1_key.pem"
  ossl req -x509 -new -key "$out/private/$1_key.pem" -sha256 -days "$days" -subj "/C=NL/O=$org/CN=$2" \
    -extensions ca -config "$out/private/ca.ext" -out "$out/$1.pem"
}
umask 022
make_ca identity_ca "Docking Test Identity CA"
make_ca permissions_ca "Docking Test Permissions CA"

# Validity of the grants: from yesterday (clock skew) for as long as the certificates.
not_before=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
[ -n "$grant_seconds" ] && not_after=$(date -u -d "+$grant_seconds seconds" +%Y-%m-%dT%H:%M:%S)

sign_doc() { # in.xml out.p7s
  ossl smime -sign -text -in "$1" -out "$2" -signer "$out/permissions_ca.pem" -inkey "$out/private/permissions_ca_key.pem"
}

topics_xml() {
  set -f # a topic may be the wildcard *
  for t in $1; do printf '              <topic>%s</topic>\n' "$t"; done
  set +f
}

# Every endpoint of docking N is in partition docking-N (dds/dock_qos.h); a grant without
# <partitions> allows only the default partition (DDS Security 1.1, 9.4.1.3).
partitions_xml='          <partitions><partition>docking-*</partition></partitions>'

permissions_xml() { # component
  pub=$(publishes "$1")
  sub=$(subscribes "$1")
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Permissions of $1 (made by deploy/security/make-test-pki.sh). Everything not allowed here is denied. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>$(subject_of "$1")</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>230</max></id_range>
        </domains>
EOF
  if [ -n "$pub" ]; then
    printf '        <publish>\n          <topics>\n%s\n          </topics>\n%s\n        </publish>\n' "$(topics_xml "$pub")" "$partitions_xml"
  fi
  if [ -n "$sub" ]; then
    printf '        <subscribe>\n          <topics>\n%s\n          </topics>\n%s\n        </subscribe>\n' "$(topics_xml "$sub")" "$partitions_xml"
  fi
  cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

# The network settings of the base config: what is inside its <Domain> element.
general_xml() { # component
  b=$base
  [ $hosts -eq 1 ] && b=$(host_base_of "$1")
  sed -n '/<Domain[ >]/,/<\/Domain>/p' "$b" | sed '1d;$d'
}

config_xml() { # component [DIR [IDENTITY_CA]]: DIR holds its identity and permissions (default OUT_DIR/component)
  d=${2:-$out/$1}
  ca=${3:-$out/identity_ca.pem}
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS config of $1 with DDS Security (made by deploy/security/make-test-pki.sh). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
$(general_xml "$1")
    <Security>
      <Authentication>
        <Library path="$plugins/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCertificate>file:$d/identity.pem</IdentityCertificate>
        <IdentityCA>file:$ca</IdentityCA>
        <PrivateKey>file:$d/identity_key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$plugins/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$out/permissions_ca.pem</PermissionsCA>
        <Governance>file:$out/governance.p7s</Governance>
        <Permissions>file:$d/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$plugins/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
EOF
}

cp "$here/governance.xml" "$out/governance.xml"
sign_doc "$out/governance.xml" "$out/governance.p7s"

for c in $components; do
  d="$out/$c"
  mkdir -p "$d"
  umask 077
  ec_key "$d/identity_key.pem"
  umask 022
  ossl req -new -key "$d/identity_key.pem" -subj "/C=NL/O=$org/CN=$c" -out "$out/private/$c.csr"
  ossl x509 -req -in "$out/private/$c.csr" -CA "$out/identity_ca.pem" -CAkey "$out/private/identity_ca_key.pem" \
    -CAcreateserial -sha256 -days "$days" -extfile "$out/private/ca.ext" -extensions leaf -out "$d/identity.pem"
  permissions_xml "$c" >"$d/permissions.xml"
  sign_doc "$d/permissions.xml" "$d/permissions.p7s"
  config_xml "$c" >"$d/cyclonedds.xml"
done

# --refused COMPONENT: identities that the stack must refuse (tests/security/security_test.sh refused)
r="$out/refused"
if [ -n "$refused" ]; then
  c=$refused
  mkdir -p "$r/expired" "$r/foreign-ca" "$r/rogue-ca" "$r/wrong-subject" "$out/private/ca-db"
  # expired: the identity CA signs a certificate valid from two days ago until yesterday
  # (openssl ca: x509 -req of OpenSSL 3.0 cannot date a certificate in the past)
  : >"$out/private/ca-db/index.txt"
  echo 1000 >"$out/private/ca-db/serial"
  printf '%s\n' "[ca]" "default_ca = expired" "[expired]" "database = $out/private/ca-db/index.txt" \
    "new_certs_dir = $out/private/ca-db" "serial = $out/private/ca-db/serial" "default_md = sha256" \
    "policy = any" "unique_subject = no" "[any]" "commonName = supplied" >"$out/private/ca-db/ca.cnf"
  umask 077
  ec_key "$r/expired/identity_key.pem"
  umask 022
  ossl req -new -key "$r/expired/identity_key.pem" -subj "/C=NL/O=$org/CN=$c" -out "$out/private/expired.csr"
  ossl ca -batch -config "$out/private/ca-db/ca.cnf" -notext -preserveDN -cert "$out/identity_ca.pem" \
    -keyfile "$out/private/identity_ca_key.pem" -startdate "$(date -u -d '-2 days' +%Y%m%d%H%M%SZ)" \
    -enddate "$(date -u -d '-1 day' +%Y%m%d%H%M%SZ)" -extfile "$out/private/ca.ext" -extensions leaf \
    -in "$out/private/expired.csr" -out "$r/expired/identity.pem"
  # foreign-ca and rogue-ca: another CA, with the identity CA's name, signs the right subject
  umask 077
  ec_key "$out/private/foreign_ca_key.pem"
  umask 022
  ossl req -x509 -new -key "$out/private/foreign_ca_key.pem" -sha256 -days "$days" \
    -subj "/C=NL/O=$org/CN=Docking Test Identity CA" -extensions ca -config "$out/private/ca.ext" -out "$r/foreign_ca.pem"
  umask 077
  ec_key "$r/foreign-ca/identity_key.pem"
  umask 022
  ossl req -new -key "$r/foreign-ca/identity_key.pem" -subj "/C=NL/O=$org/CN=$c" -out "$out/private/foreign.csr"
  ossl x509 -req -in "$out/private/foreign.csr" -CA "$r/foreign_ca.pem" -CAkey "$out/private/foreign_ca_key.pem" \
    -CAcreateserial -CAserial "$out/private/foreign_ca.srl" -sha256 -days "$days" -extfile "$out/private/ca.ext" \
    -extensions leaf -out "$r/foreign-ca/identity.pem"
  cp -p "$r/foreign-ca/identity.pem" "$r/foreign-ca/identity_key.pem" "$r/rogue-ca/"
  # wrong-subject: a genuine certificate, for another subject than the grant's
  umask 077
  ec_key "$r/wrong-subject/identity_key.pem"
  umask 022
  ossl req -new -key "$r/wrong-subject/identity_key.pem" -subj "/C=NL/O=$org/CN=dock-impostor" -out "$out/private/impostor.csr"
  ossl x509 -req -in "$out/private/impostor.csr" -CA "$out/identity_ca.pem" -CAkey "$out/private/identity_ca_key.pem" \
    -CAcreateserial -sha256 -days "$days" -extfile "$out/private/ca.ext" -extensions leaf -out "$r/wrong-subject/identity.pem"
  # each with COMPONENT's genuine signed grant
  for k in expired foreign-ca rogue-ca wrong-subject; do
    cp "$out/$c/permissions.xml" "$out/$c/permissions.p7s" "$r/$k/"
    ca="$out/identity_ca.pem"
    [ $k = rogue-ca ] && ca="$r/foreign_ca.pem"
    config_xml "$c" "$r/$k" "$ca" >"$r/$k/cyclonedds.xml"
  done
fi
rm -f "$out"/private/*.csr "$out"/*.srl "$r"/*.srl
echo "make-test-pki.sh: made $out (plugins in $plugins; $(echo $components | wc -w) identities)"
