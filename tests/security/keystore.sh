#!/bin/sh
# dock-keystore as a new integrator uses it (issue 11, item 5), on loopback only: every keystore
# here is made with --loopback (deploy/cyclonedds-loopback.xml plus <Security>), and the test
# checks that before anything starts.
#
# Usage: keystore.sh CASE BIN SRC BUILD WORK DOMAIN
#   moved          a CA and a keystore made by the tool, the keystore moved (mv) elsewhere: the
#                  secured stack starts from it with --security-dir, case F byte-identical to
#                  dock-sim's; one node from it with --dds-config, from another working directory;
#                  `dock-keystore check` passes; no config names an absolute path
#   ca-apart       the CA is never in the keystore nor the keystore in the CA (refused, exit 2);
#                  an existing CA is never overwritten (exit 2, not a byte changed); no private
#                  key in the keystore but the roles' own; the installed tree (cmake --install)
#                  holds no key or certificate, and its dock-keystore makes a keystore that checks;
#                  --host HOST configs are the host's role config plus <Security>, and
#                  deploy/avionics/roles.txt agrees with the units
#   renew          renewing one host (--host gnc) gives dock-gnc a new key and certificate and
#                  leaves every other role's files untouched (content and modification time);
#                  the stack still runs, case F byte-identical to dock-sim's
#   not-yet-valid  a certificate whose validity starts 1 h from now (this host's clock 1 h behind
#                  the issuing machine's) is refused at start: exit 2, one line naming the
#                  certificate, its start, the host clock and the clock agreement; before the
#                  swap, the genuine certificate starts (the control)
# Exits 0 if the checks hold, 1 (saying which) if not.
set -u
case_=$1 bin=$2 src=$3 build=$4 work=$5 domain=$6
ks="$bin/dock-keystore"
roles="dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
[ -x "$ks" ] || fail "$ks is not built"

# make_keystore DIR [ROLES]: a CA in WORK/ca and a loopback keystore DIR of ROLES (default all)
make_keystore() {
  [ -d "$work/ca" ] || "$ks" init-ca "$work/ca" >"$work/init-ca.log" 2>&1 || fail "init-ca: $(cat "$work/init-ca.log")"
  "$ks" host --loopback "$work/ca" "$1" ${2:---all} >"$work/host.log" 2>&1 || fail "host: $(cat "$work/host.log")"
  for c in "$1"/*/cyclonedds.xml; do
    grep -q 'NetworkInterface name="lo"' "$c" && grep -q '<AllowMulticast>false</AllowMulticast>' "$c" ||
      fail "$c is not loopback-only: nothing is started with it"
  done
}

# the secured stack from KEYSTORE, case F, against dock-sim's run (made once per case)
stack_matches_sim() { # KEYSTORE OUT
  [ -d "$work/sim" ] || "$bin/dock-sim" --out "$work/sim" >"$work/sim.txt" 2>&1 || fail "dock-sim: $(tail -3 "$work/sim.txt")"
  # from another working directory: nothing may depend on where the keystore was made or where we are
  (cd / && timeout 150 "$bin/dock-launch" --security-dir "$1" --domain "$domain" --no-plot --startup-timeout 20 \
    --out "$2" >"$2.txt" 2>"$2.err") || fail "dock-launch --security-dir $1 exited $?: $(grep -v 'deadline missed' "$2.err" | tail -n 8)"
  for r in $roles; do
    grep -q "^$r: STARTING .*file://$1/$r/cyclonedds.xml\$" "$2.err" || fail "$r did not start with $1/$r/cyclonedds.xml"
  done
  cmp "$work/sim/trajectory.csv" "$2/trajectory.csv" || fail "$2/trajectory.csv differs from dock-sim's"
  cmp "$work/sim/summary.json" "$2/summary.json" || fail "$2/summary.json differs from dock-sim's"
  echo "stack from $1: $(sed -n 's/^verdict *//p' "$2.txt"), trajectory and summary = dock-sim's"
}

# every file of a keystore but ROLE's, with its content hash and modification time
snapshot() { # KEYSTORE SKIP_ROLE
  (cd "$1" && find . -type f ! -path "./$2/*" | sort | while read -r f; do
    printf '%s %s %s\n' "$f" "$(sha256sum <"$f" | cut -c1-64)" "$(stat -c '%i %.9Y' "$f")"
  done)
}

case "$case_" in
  modes)
    # the keystore made under umask 000 is not writable by others (the tool sets its own umask);
    # check refuses a role folder made group- or world-writable, and one given to another owner
    (umask 000 && make_keystore "$work/ks" dock-plant)
    perm=$(stat -c %a "$work/ks")
    [ "$perm" = 755 ] || fail "the keystore root made under umask 000 is mode $perm, not 755"
    "$ks" check "$work/ks" >"$work/check-ok.txt" 2>&1 || fail "check of a fresh keystore failed: $(cat "$work/check-ok.txt")"
    chmod 0777 "$work/ks/dock-plant"
    "$ks" check "$work/ks" >"$work/check-777.txt" 2>&1 && fail "check passed a world-writable role folder"
    grep -q "writable by others or not ours: $work/ks/dock-plant (mode 777" "$work/check-777.txt" ||
      fail "check did not name the world-writable folder: $(cat "$work/check-777.txt")"
    chmod 0755 "$work/ks/dock-plant"
    chmod g+w "$work/ks/dock-plant/identity.pem"
    "$ks" check "$work/ks" >"$work/check-gw.txt" 2>&1 && fail "check passed a group-writable certificate"
    chmod g-w "$work/ks/dock-plant/identity.pem"
    chown nobody "$work/ks/dock-plant/permissions.p7s" 2>/dev/null || fail "cannot chown to nobody (run as root)"
    "$ks" check "$work/ks" >"$work/check-owner.txt" 2>&1 && fail "check passed a file another user owns"
    grep -q "owner nobody" "$work/check-owner.txt" || fail "check did not name the foreign owner: $(cat "$work/check-owner.txt")"
    echo "ok: umask 000 gave a 755 keystore; check refused a 777 folder, a group-writable certificate and a foreign owner" ;;
  moved)
    make_keystore "$work/made/keystore"
    grep -l 'file:/' "$work"/made/keystore/*/cyclonedds.xml && fail "a config names an absolute path (above)"
    mkdir -p "$work/elsewhere/deeper"
    mv "$work/made/keystore" "$work/elsewhere/deeper/moved" || fail "cannot move the keystore"
    rmdir "$work/made"
    moved="$work/elsewhere/deeper/moved"
    "$ks" check "$moved" >"$work/check.txt" 2>&1 || fail "check of the moved keystore: $(cat "$work/check.txt")"
    [ "$(grep -c ': ok ' "$work/check.txt")" -eq 6 ] || fail "check did not pass 6 roles: $(cat "$work/check.txt")"
    stack_matches_sim "$moved" "$work/run"
    # --dds-config names the role's config itself; the node finds its files beside it
    (cd / && "$bin/dock-plant" --domain "$domain" --dds-config "$moved/dock-plant/cyclonedds.xml" --startup-timeout 1 \
      >/dev/null 2>"$work/plant.err")
    rc=$?
    [ $rc -eq 1 ] && grep -q "no ScenarioParams within 1 s" "$work/plant.err" ||
      fail "dock-plant --dds-config of the moved keystore: exit $rc: $(head -n 4 "$work/plant.err")"
    echo "ok: a keystore moved after it was made starts the secured stack (--security-dir) and a node (--dds-config)"
    ;;

  ca-apart)
    make_keystore "$work/keystore"
    # an existing CA is never overwritten: refused, not a byte changed
    (cd "$work/ca" && find . -type f | sort | xargs sha256sum) >"$work/ca.before"
    "$ks" init-ca "$work/ca" >"$work/again.out" 2>&1
    rc=$?
    [ $rc -eq 2 ] && grep -q "is never overwritten" "$work/again.out" || fail "init-ca over an existing CA: exit $rc, $(cat "$work/again.out")"
    (cd "$work/ca" && find . -type f | sort | xargs sha256sum) | cmp -s - "$work/ca.before" || fail "init-ca changed the existing CA"
    # the keystore and the CA apart, either way round
    for pair in "$work/ca $work/ca/keystore" "$work/keystore/ca $work/keystore"; do
      set -- $pair
      if [ "$1" = "$work/keystore/ca" ]; then
        "$ks" init-ca "$1" >/dev/null 2>&1 || fail "cannot make a CA inside the keystore to try it"
      fi
      "$ks" host --loopback "$1" "$2" dock-gnc >"$work/apart.out" 2>&1
      rc=$?
      [ $rc -eq 2 ] && grep -q "must be apart" "$work/apart.out" || fail "host $1 $2: exit $rc, $(cat "$work/apart.out")"
    done
    rm -rf "$work/keystore/ca"
    [ ! -e "$work/ca/keystore" ] || fail "a refused keystore was made inside the CA"
    # no private key in the keystore but the roles' own, each its certificate's, mode 0600
    keys=$(grep -rlE -- "-----BEGIN ([A-Z]+ )?PRIVATE KEY-----" "$work/keystore" | sort)
    want=$(for r in $roles dock-console; do echo "$work/keystore/$r/identity_key.pem"; done | sort)
    [ "$keys" = "$want" ] || fail "private keys in the keystore: $(echo $keys), expected only the roles' identity_key.pem"
    for k in $keys; do
      for c in identity_ca permissions_ca; do
        [ "$(openssl pkey -in "$k" -pubout)" != "$(openssl x509 -in "$work/ca/$c.pem" -noout -pubkey)" ] ||
          fail "$k is the $c's key"
      done
    done
    "$ks" check "$work/keystore" >"$work/check.txt" 2>&1 || fail "check: $(cat "$work/check.txt")"
    # --host HOST: each role's config is its avionics host's role config plus <Security> (never run here)
    "$ks" host "$work/ca" "$work/hosts" --host sim >"$work/hosts.log" 2>&1 || fail "host --host sim: $(cat "$work/hosts.log")"
    [ "$(ls "$work/hosts")" = "$(printf 'dock-console\ndock-plant\ndock-recorder')" ] || fail "--host sim made $(ls "$work/hosts" | tr '\n' ' ')"
    "$ks" host "$work/ca" "$work/hosts" --host gnc >/dev/null 2>&1 && "$ks" host "$work/ca" "$work/hosts" --host chaser >/dev/null 2>&1 &&
      "$ks" host "$work/ca" "$work/hosts" --host target >/dev/null 2>&1 || fail "host --host gnc/chaser/target failed"
    while read -r role host; do
      case $role in '' | '#'*) continue ;; esac
      if [ "$role" != dock-console ]; then
        unit="$src/deploy/avionics/systemd/$role.service.in"
        # the unit runs the role's keystore folder (made from cyclonedds-HOST.xml, checked below)
        grep -q "^ExecStart=.* --security-dir [^ ]*/keystore " "$unit" && grep -q "^WantedBy=dock-$host\.target" "$unit" ||
          fail "deploy/avionics/roles.txt runs $role on $host, its unit does not"
      fi
      sed -n '/<Domain[ >]/,/<\/Domain>/p' "$src/deploy/avionics/cyclonedds-$host.xml" | sed '1d;$d' >"$work/want"
      sed -n '/<Domain[ >]/,/<Security>/p' "$work/hosts/$role/cyclonedds.xml" | sed '1d;$d' >"$work/got"
      cmp -s "$work/want" "$work/got" || fail "$role's config is not cyclonedds-$host.xml plus <Security>: $(diff "$work/want" "$work/got" | head -n 4)"
    done <"$src/deploy/avionics/roles.txt"
    for u in "$src"/deploy/avionics/systemd/*.service.in; do
      grep -q "^$(basename "$u" .service.in) " "$src/deploy/avionics/roles.txt" || fail "$u has no row in deploy/avionics/roles.txt"
    done
    # the installed tree: no key, no certificate; its own dock-keystore makes a keystore that checks
    cmake --install "$build" --prefix "$work/inst" >"$work/install.log" 2>&1 || fail "cmake --install: $(tail -n 3 "$work/install.log")"
    [ -x "$work/inst/bin/dock-keystore" ] && [ -r "$work/inst/share/impact_docking/security/grants.txt" ] ||
      fail "dock-keystore or its data is not installed"
    found=$(grep -rlE -- "-----BEGIN ([A-Z]+ )?(PRIVATE KEY|CERTIFICATE)-----" "$work/inst"; find "$work/inst" -name '*.pem' -o -name '*.p7s')
    [ -z "$found" ] || fail "keys or certificates installed: $(echo $found)"
    mv "$work/inst" "$work/inst-moved" # relocatable: it finds its data beside itself
    "$work/inst-moved/bin/dock-keystore" init-ca "$work/ca2" >/dev/null 2>&1 &&
      "$work/inst-moved/bin/dock-keystore" host --loopback "$work/ca2" "$work/ks2" --all >/dev/null 2>&1 &&
      "$work/inst-moved/bin/dock-keystore" check "$work/ks2" >"$work/check2.txt" 2>&1 ||
      fail "the installed dock-keystore: $(cat "$work/check2.txt" 2>/dev/null)"
    echo "ok: CA and keystore kept apart, the CA never overwritten, only the roles' keys in the keystore, none installed"
    ;;

  renew)
    make_keystore "$work/keystore"
    ksd="$work/keystore"
    snapshot "$ksd" dock-gnc >"$work/before"
    [ "$(wc -l <"$work/before")" -ge 40 ] || fail "the snapshot holds only $(wc -l <"$work/before") files"
    old_serial=$(openssl x509 -in "$ksd/dock-gnc/identity.pem" -noout -serial)
    old_key=$(openssl pkey -in "$ksd/dock-gnc/identity_key.pem" -pubout)
    sleep 1 # a rewritten file would show a later modification time
    "$ks" host --loopback "$work/ca" "$ksd" --host gnc >"$work/renew.log" 2>&1 || fail "renew --host gnc: $(cat "$work/renew.log")"
    grep -q "made 1 role(s) in .*: dock-gnc " "$work/renew.log" || fail "renew: $(cat "$work/renew.log")"
    snapshot "$ksd" dock-gnc | diff "$work/before" - >"$work/diff" || fail "renewing gnc changed other roles' files: $(head -n 6 "$work/diff")"
    [ "$(openssl x509 -in "$ksd/dock-gnc/identity.pem" -noout -serial)" != "$old_serial" ] || fail "dock-gnc's certificate was not renewed"
    [ "$(openssl pkey -in "$ksd/dock-gnc/identity_key.pem" -pubout)" != "$old_key" ] || fail "dock-gnc's key was not renewed"
    [ -z "$(ls -A "$ksd" | grep -v '^dock-')" ] || fail "the renewal left files behind: $(ls -A "$ksd")"
    "$ks" check "$ksd" >"$work/check.txt" 2>&1 || fail "check after the renewal: $(cat "$work/check.txt")"
    stack_matches_sim "$ksd" "$work/run"
    echo "ok: renewing one host changed only its role's files; the stack runs as before"
    ;;

  not-yet-valid)
    make_keystore "$work/keystore" dock-impedance
    d="$work/keystore/dock-impedance"
    # the control: the genuine certificate starts (and gives up: no peers)
    "$bin/dock-impedance" --domain "$domain" --security-dir "$work/keystore" --startup-timeout 1 >/dev/null 2>"$work/genuine.err"
    rc=$?
    [ $rc -eq 1 ] && grep -q "dock-impedance: STARTING" "$work/genuine.err" || fail "control: the genuine identity: exit $rc, $(head -n 3 "$work/genuine.err")"
    grep -q "not valid yet" "$work/genuine.err" && fail "control: the genuine identity is called not valid yet"
    # the identity CA signs the role's key valid from 1 h ahead: what a host 1 h behind sees
    offset=3600
    openssl req -new -key "$d/identity_key.pem" -subj "/C=NL/O=Impact Docking/CN=dock-impedance" -out "$work/late.csr" 2>/dev/null &&
      KS_CA_DIR="$work/ca" openssl ca -batch -config "$work/ca/openssl.cnf" -cert "$work/ca/identity_ca.pem" \
        -keyfile "$work/ca/identity_ca_key.pem" -in "$work/late.csr" -notext -preserveDN -extensions leaf_ext \
        -startdate "$(date -u -d "+$offset seconds" +%Y%m%d%H%M%SZ)" -enddate "$(date -u -d '+2 days' +%Y%m%d%H%M%SZ)" \
        -out "$d/identity.pem" >"$work/ca.log" 2>&1 || fail "cannot make the late certificate: $(tail -n 3 "$work/ca.log")"
    start=$(openssl x509 -in "$d/identity.pem" -noout -startdate | sed 's/^notBefore=//')
    t0=$(date +%s)
    "$bin/dock-impedance" --domain "$domain" --security-dir "$work/keystore" --startup-timeout 5 >/dev/null 2>"$work/late.err"
    rc=$?
    took=$(($(date +%s) - t0))
    cat "$work/late.err"
    [ $rc -eq 2 ] || fail "a certificate valid from 1 h ahead: exit $rc, expected 2 (bad input)"
    [ "$(wc -l <"$work/late.err")" -eq 1 ] || fail "more than one line"
    grep -Eq "^dock-impedance: DDS Security: the identity certificate $d/identity.pem is not valid yet: valid from [0-9-]+ [0-9:]+ UTC, and this host's clock says [0-9-]+ [0-9:]+ UTC \(3[56][0-9][0-9] s earlier\); this host's clock must agree with the issuing machine's" \
      "$work/late.err" || fail "the line does not name the certificate, its start, the clock and the agreement"
    from=$(sed -n 's/.*valid from \([0-9-]* [0-9:]*\) UTC.*/\1/p' "$work/late.err")
    [ "$(date -u -d "$from" +%s)" = "$(date -u -d "$start" +%s)" ] || fail "the line says valid from $from, the certificate $start"
    [ $took -le 2 ] || fail "the refusal took $took s"
    "$ks" check "$work/keystore" >"$work/check.txt" 2>&1 && fail "check passes a certificate not valid yet: $(cat "$work/check.txt")"
    grep -q "^dock-impedance: FAIL: .*not yet valid" "$work/check.txt" || fail "check does not say it: $(cat "$work/check.txt")"
    echo "ok: a certificate not valid yet by this host's clock is refused at start (exit 2, one line); check names it"
    ;;

  *) echo "keystore.sh: unknown case $case_"; exit 2 ;;
esac
exit 0
