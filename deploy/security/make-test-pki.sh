#!/bin/sh
# A complete DDS Security set-up of the docking stack for the tests, made by dock-keystore
# (tools/dock_keystore.sh, sourced: its openssl logic exists once): a test CA apart from the
# keystore, one role folder per component of grants.txt (identity, signed grant, signed
# governance, CA certificates, Cyclone config), and, with --refused, identities its peers must
# refuse. Unlike `dock-keystore host`, the configs' file: paths are pinned to where they were
# made: the tests copy and edit them (a tampered grant, a forged one). A deployment uses
# dock-keystore itself (docs/security.md).
#
# Usage: make-test-pki.sh [--avionics | --hosts | --base FILE] [--lib-dir DIR] [--days N] [--grant-seconds S]
#                         [--grants FILE] [--refused COMPONENT] [--ca DIR] OUT_DIR
#   (default)    every config's network settings from deploy/cyclonedds-loopback.xml
#   --base FILE  from the Cyclone XML FILE (everything inside its <Domain>); --avionics is
#                --base deploy/cyclonedds-avionics.xml
#   --hosts      each component's from the role config of its avionics host,
#                deploy/avionics/cyclonedds-HOST.xml, HOST its row of deploy/avionics/roles.txt
#                (the config its systemd unit starts it with; dock-console on the sim host)
#   --lib-dir DIR  name the security plugins by their paths in DIR (default: by name)
#   --days N     validity of the CA, certificates and grants (default 3650)
#   --grant-seconds S  grants that end S seconds from now (a test of expiry mid-run)
#   --grants FILE  the policy (default grants.txt beside this script)
#   --refused COMPONENT  also make identities of COMPONENT that its peers must refuse, each a
#                complete role folder OUT_DIR/refused/KIND/ (COMPONENT's genuine signed grant):
#                  expired       a certificate of the identity CA valid only until yesterday
#                  foreign-ca    the right subject, signed by another CA with the identity CA's
#                                very name; the config trusts the real identity CA
#                  rogue-ca      the same certificate, and the config trusts that other CA (an
#                                insider with its own trust anchor: it starts, its peers refuse it)
#                  wrong-subject a valid certificate of the identity CA for CN=dock-impostor
#   --ca DIR     where the test CA goes (default OUT_DIR.ca, beside OUT_DIR, never inside it)
#
# OUT_DIR and the CA folder are replaced if they exist (test material). OUT_DIR/<component>/
# holds identity.pem, identity_key.pem (0600), identity_ca.pem, permissions_ca.pem,
# governance.p7s, permissions.xml, permissions.p7s and cyclonedds.xml, for every component of
# grants.txt: dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder, and
# dock-console (a read-only monitoring console: reads everything, writes nothing).
set -eu

here=$(cd "$(dirname "$0")" && pwd)
DOCK_KEYSTORE_LIB=1 . "$here/../../tools/dock_keystore.sh"
ks_prog=make-test-pki.sh
ks_data=$(cd "$here/.." && pwd)

base="$ks_data/cyclonedds-loopback.xml" lib_dir="" days=3650 grant_seconds="" grants="$here/grants.txt" refused="" ca=""
while [ $# -gt 1 ]; do
  case "$1" in
    --avionics) base="$ks_data/cyclonedds-avionics.xml"; shift ;;
    --hosts) base=""; shift ;;
    --base) base=$2; shift 2 ;;
    --lib-dir) lib_dir=$2; shift 2 ;;
    --days) days=$2; shift 2 ;;
    --grant-seconds) grant_seconds=$2; shift 2 ;;
    --grants) grants=$2; shift 2 ;;
    --refused) refused=$2; shift 2 ;;
    --ca) ca=$2; shift 2 ;;
    *) ks_bad "unknown option '$1'" ;;
  esac
done
[ $# -eq 1 ] || ks_bad "usage: make-test-pki.sh [--avionics | --hosts | --base FILE] [--lib-dir DIR] [--days N] [--grant-seconds S] [--grants FILE] [--refused COMPONENT] [--ca DIR] OUT_DIR"
out=$(ks_abs "$1")
ca=$(ks_abs "${ca:-$out.ca}")
if [ -n "$refused" ]; then
  ks_grants=$grants
  case " $(ks_roles_of_grants) " in *" $refused "*) ;; *) ks_bad "--refused $refused: not a component of $grants" ;; esac
fi

rm -rf "$out" "$ca"
# the CA outlives the certificates it signs by a day: they are not cut short to its end
ks_main init-ca --org "Impact Docking Test" --days $((days + 1)) "$ca" >/dev/null
ks_main host --days "$days" ${grant_seconds:+--grant-seconds "$grant_seconds"} ${base:+--base "$base"} \
  --grants "$grants" ${lib_dir:+--lib-dir "$lib_dir"} "$ca" "$out" --all >/dev/null

# --refused COMPONENT: the genuine role folder, with the identity swapped (security_test.sh refused-identity)
if [ -n "$refused" ]; then
  ks_work=$(mktemp -d)
  trap ks_cleanup EXIT
  ks_log="$ks_work/openssl.log"
  ks_read_ca "$ca"
  r="$out/refused"
  now=$(ks_now)
  mkdir -p "$r"
  for k in expired foreign-ca rogue-ca wrong-subject; do cp -rp "$out/$refused" "$r/$k"; done
  # expired: the identity CA signs a certificate valid from two days ago until yesterday
  ks_ec_key "$r/expired/identity_key.pem"
  ks_issue "$ca" identity_ca "$r/expired/identity_key.pem" "$(ks_subject "$refused")" $((now - 172800)) $((now - 86400)) \
    "$r/expired/identity.pem"
  # foreign-ca and rogue-ca: another CA, with the identity CA's very name, signs the right subject
  ks_new_ca_dir "$ks_work/foreign" "$ks_ca_org" "$ks_ca_country" $((now - 86400)) $((now + days * 86400))
  ks_ec_key "$r/foreign-ca/identity_key.pem"
  ks_issue "$ks_work/foreign" identity_ca "$r/foreign-ca/identity_key.pem" "$(ks_subject "$refused")" $((now - 86400)) \
    $((now + days * 86400)) "$r/foreign-ca/identity.pem"
  cp -p "$r/foreign-ca/identity.pem" "$r/foreign-ca/identity_key.pem" "$r/rogue-ca/"
  cp "$ks_work/foreign/identity_ca.pem" "$r/rogue-ca/identity_ca.pem"
  # wrong-subject: a genuine certificate, for another subject than the grant's
  ks_ec_key "$r/wrong-subject/identity_key.pem"
  ks_issue "$ca" identity_ca "$r/wrong-subject/identity_key.pem" "$(ks_subject dock-impostor)" $((now - 86400)) \
    $((now + days * 86400)) "$r/wrong-subject/identity.pem"
fi

# pin every config's files to its folder as made (the tests copy and edit these configs)
for c in "$out"/*/cyclonedds.xml "$out"/refused/*/cyclonedds.xml; do
  [ -f "$c" ] || continue
  d=$(dirname "$c")
  sed -i -e "s|file:\${DOCK_ROLE_DIR}/|file:$d/|" \
    -e "s|^<CycloneDDS |<!-- make-test-pki.sh: the file: paths pinned to $d (a test set-up) -->\n&|" "$c"
done
echo "make-test-pki.sh: made $out (CA apart in $ca; $(ls -d "$out"/*/ | grep -vc '/refused/$') identities)"
