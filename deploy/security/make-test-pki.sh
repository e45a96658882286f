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
# the tool's functions set plain global names (days, ca, base, now, ...): this script's own are t_*

t_base="$ks_data/cyclonedds-loopback.xml" t_lib_dir="" t_days=3650 t_grant_seconds="" t_grants="$here/grants.txt" t_refused="" t_ca=""
while [ $# -gt 1 ]; do
  case "$1" in
    --avionics) t_base="$ks_data/cyclonedds-avionics.xml"; shift ;;
    --hosts) t_base=""; shift ;;
    --base) t_base=$2; shift 2 ;;
    --lib-dir) t_lib_dir=$2; shift 2 ;;
    --days) t_days=$2; shift 2 ;;
    --grant-seconds) t_grant_seconds=$2; shift 2 ;;
    --grants) t_grants=$2; shift 2 ;;
    --refused) t_refused=$2; shift 2 ;;
    --ca) t_ca=$2; shift 2 ;;
    *) ks_bad "unknown option '$1'" ;;
  esac
done
[ $# -eq 1 ] || ks_bad "usage: make-test-pki.sh [--avionics | --hosts | --base FILE] [--lib-dir DIR] [--days N] [--grant-seconds S] [--grants FILE] [--refused COMPONENT] [--ca DIR] OUT_DIR"
t_out=$(ks_abs "$1")
t_ca=$(ks_abs "${t_ca:-$t_out.ca}")
if [ -n "$t_refused" ]; then
  ks_grants=$t_grants
  case " $(ks_roles_of_grants) " in *" $t_refused "*) ;; *) ks_bad "--refused $t_refused: not a component of $t_grants" ;; esac
fi

rm -rf "$t_out" "$t_ca"
# the CA outlives the certificates it signs by a day: they are not cut short to its end
ks_main init-ca --org "Impact Docking Test" --days $((t_days + 1)) "$t_ca" >/dev/null
ks_main host --days "$t_days" ${t_grant_seconds:+--grant-seconds "$t_grant_seconds"} ${t_base:+--base "$t_base"} \
  --grants "$t_grants" ${t_lib_dir:+--lib-dir "$t_lib_dir"} "$t_ca" "$t_out" --all >/dev/null

# --refused COMPONENT: the genuine role folder, with the identity swapped (security_test.sh refused-identity)
if [ -n "$t_refused" ]; then
  ks_work=$(mktemp -d)
  trap ks_cleanup EXIT
  ks_log="$ks_work/openssl.log"
  ks_read_ca "$t_ca"
  t_r="$t_out/refused"
  t_now=$(ks_now)
  mkdir -p "$t_r"
  for t_k in expired foreign-ca rogue-ca wrong-subject; do cp -rp "$t_out/$t_refused" "$t_r/$t_k"; done
  # expired: the identity CA signs a certificate valid from two days ago until yesterday
  ks_ec_key "$t_r/expired/identity_key.pem"
  ks_issue "$t_ca" identity_ca "$t_r/expired/identity_key.pem" "$(ks_subject "$t_refused")" $((t_now - 172800)) $((t_now - 86400)) \
    "$t_r/expired/identity.pem"
  # foreign-ca and rogue-ca: another CA, with the identity CA's very name, signs the right subject
  ks_new_ca_dir "$ks_work/foreign" "$ks_ca_org" "$ks_ca_country" $((t_now - 86400)) $((t_now + t_days * 86400))
  ks_ec_key "$t_r/foreign-ca/identity_key.pem"
  ks_issue "$ks_work/foreign" identity_ca "$t_r/foreign-ca/identity_key.pem" "$(ks_subject "$t_refused")" $((t_now - 86400)) \
    $((t_now + t_days * 86400)) "$t_r/foreign-ca/identity.pem"
  cp -p "$t_r/foreign-ca/identity.pem" "$t_r/foreign-ca/identity_key.pem" "$t_r/rogue-ca/"
  cp "$ks_work/foreign/identity_ca.pem" "$t_r/rogue-ca/identity_ca.pem"
  # wrong-subject: a genuine certificate, for another subject than the grant's
  ks_ec_key "$t_r/wrong-subject/identity_key.pem"
  ks_issue "$t_ca" identity_ca "$t_r/wrong-subject/identity_key.pem" "$(ks_subject dock-impostor)" $((t_now - 86400)) \
    $((t_now + t_days * 86400)) "$t_r/wrong-subject/identity.pem"
fi

# pin every config's files to its folder as made (the tests copy and edit these configs)
for t_c in "$t_out"/*/cyclonedds.xml "$t_out"/refused/*/cyclonedds.xml; do
  [ -f "$t_c" ] || continue
  t_d=$(dirname "$t_c")
  sed -i -e "s|file:\${DOCK_ROLE_DIR}/|file:$t_d/|" \
    -e "s|^<CycloneDDS |<!-- make-test-pki.sh: the file: paths pinned to $t_d (a test set-up) -->\n&|" "$t_c"
done
echo "make-test-pki.sh: made $t_out (CA apart in $t_ca; $(ls -d "$t_out"/*/ | grep -vc '/refused/$') identities)"
