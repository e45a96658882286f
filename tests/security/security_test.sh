#!/bin/sh
# DDS Security tests of the docking stack, on loopback only (every participant runs with a
# loopback-only Cyclone config: deploy/cyclonedds-loopback.xml or the per-component configs
# that deploy/security/make-test-pki.sh writes).
#
# Usage: security_test.sh CASE BIN_DIR TEST_BIN_DIR SRC_DIR PKI_DIR WORK DOMAIN
#   pki          make the test PKI into PKI_DIR (the fixture of the other cases) and check it
#   encrypted    the authorised stack latches as dock-sim does, with encryption on; a capture on
#                lo shows no topic or type name in discovery or data (the same capture of an
#                unsecured run does); topic names appear only inside the signed permissions
#                documents that the authentication handshake carries in the clear (docs/security.md)
#   no-creds     a participant without credentials discovers no endpoint, topic or sample of a
#                running secure stack
#                (a read-only console with credentials, in the same run, sees it all)
#   no-write     a valid identity without the ActuatorCommand write grant cannot create that
#                writer; an intruder with a forged grant can, but the plant never receives a
#                sample from it (the run equals dock-sim's, no command rejected)
#   avionics     make-test-pki.sh --avionics makes configs that Cyclone accepts (addresses 127.0.0.1)
#   refused-identity
#                an expired identity certificate, one signed by a CA that is not the identity CA
#                (trusting the real CA, or its own), and a valid certificate whose subject is not
#                its grant's: none joins (dock-doctor with the console identity never sees its
#                endpoints, while the genuine identity's control run shows them), each is refused
#                with its reason in one line, and the node exits 1 within bounded time
#   matrix       every identity (5 components, dock-console) tries a writer and a reader of every
#                topic: the local access control creates exactly what grants.txt allows and
#                refuses the rest; every granted endpoint matches the granted remote ones, and an
#                intruder with a forged all-topics grant gets its endpoints but matches no one
#   tampered-permissions / tampered-governance
#                a permissions or governance document edited after signing is refused at start-up
# Exits 0 if the checks hold, 1 (saying which) if not.
set -u
case_=$1 bin=$2 tbin=$3 src=$4 pki=$5 work=$6 domain=$7
roles="dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder"
loopback="$src/deploy/cyclonedds-loopback.xml"
fail() { echo "FAIL: $*"; exit 1; }

rm -rf "$work" && mkdir -p "$work" || exit 1
# the encrypted case judges the wire with tshark's RTPS dissector: without it the test cannot
# show what it claims, so it fails (CI installs it: scripts/packages/security.txt), never skips
[ "$case_" != encrypted ] || command -v tshark >/dev/null ||
  fail "tshark is not installed (scripts/packages/security.txt): the capture checks cannot run"
pids=""
cleanup() {
  for p in $pids; do kill "$p" 2>/dev/null; done
  for p in $pids; do wait "$p" 2>/dev/null; done
}
trap cleanup EXIT
trap 'exit 1' HUP INT TERM

# One link per role to secure_role.sh: dock-launch --replace ROLE=LINK gives each its own config.
make_roles() {
  mkdir -p "$work/roles"
  for r in $roles; do ln -sf "$src/tests/security/secure_role.sh" "$work/roles/$r"; done
}
replace_flags() { for r in $roles; do printf ' --replace %s=%s/roles/%s' "$r" "$work" "$r"; done; }

# secure_launch OUT [FLAG]...: the authorised stack, every component with its own identity.
secure_launch() {
  out=$1
  shift
  # shellcheck disable=SC2046
  DOCK_SEC_DIR=$pki DOCK_REAL_BIN=$bin "$bin/dock-launch" --domain "$domain" --no-plot --timeout 60 \
    --startup-timeout 20 $(replace_flags) "$@" --out "$out" >"$out.txt" 2>"$out.err"
}

sim_reference() {
  "$bin/dock-sim" --out "$work/sim" >"$work/sim.txt" 2>"$work/sim.err" || fail "dock-sim failed: $(cat "$work/sim.err")"
}

same_as_sim() { # DIR
  cmp "$work/sim/trajectory.csv" "$1/trajectory.csv" || fail "$1/trajectory.csv differs from dock-sim's"
  cmp "$work/sim/summary.json" "$1/summary.json" || fail "$1/summary.json differs from dock-sim's"
}

# RTPS on this test's domain only (ports 7400 + 250 d + 0..60), whatever else runs in parallel.
port_lo=$((7400 + 250 * domain))
port_hi=$((port_lo + 60))
capture_filter="udp and udp[8:4] == 0x52545053 and udp portrange $port_lo-$port_hi"
capture_pid=""
capture_start() { # FILE
  # tshark only: its dissector is what sees topic names and SRTPS prefixes (a raw capture could not)
  tshark -i lo -n -q -f "$capture_filter" -w "$1" >"$1.log" 2>&1 &
  capture_pid=$!
  pids="$pids $capture_pid"
  # the capture must be listening before the first packet
  i=0
  while [ $i -lt 100 ] && ! grep -q "Capturing on" "$1.log" 2>/dev/null; do sleep 0.1; i=$((i + 1)); done
  grep -q "Capturing on" "$1.log" || fail "the capture did not start: $(cat "$1.log")"
  sleep 0.3
}
capture_stop() {
  sleep 0.3
  kill -INT "$capture_pid" 2>/dev/null
  wait "$capture_pid" 2>/dev/null
}
topic_names="ActuatorCommand|ProbeSensor|LatchSensor|RelNavSensor|ThrustCommand|PlantTruth|LatchStatus|ScenarioParams|ApproachPlan|ComponentHealth|FaultReport"
# One dissector pass over a capture: FILE.fields gets, per RTPS packet, its submessage ids and
# the topic and type names the dissector finds in discovery (SEDP) messages.
dissect() { # FILE
  tshark -o udp.try_heuristic_first:TRUE -r "$1" -n -T fields -E separator=/t -e rtps.sm.id -e rtps.param.topicName -e rtps.param.typeName \
    >"$1.fields" 2>/dev/null || fail "tshark could not read $1"
}
dissected_names() { cut -f2- "$1.fields" | tr '\t,' '\n\n' | grep -v '^$' | sort -u; }
packets_in() { wc -l <"$1.fields" | tr -d ' '; }
srtps_packets_in() { cut -f1 "$1.fields" | grep -c '0x33'; } # SRTPS_PREFIX: a protected message
# plain-text names anywhere in the packets, except inside the <topic> elements of a permissions
# document (the authentication handshake carries each participant's signed grant in the clear)
raw_names_outside_grants() { # FILE
  LC_ALL=C grep -a -o -E ".{0,7}($topic_names)|Docking::[A-Za-z]+" "$1" | grep -v '^<topic>' | sort -u
}
# what the participant announcements (SPDP, clear by design) say about who and where: entity
# names, user data that spells a component (hex of "dock-"), and Cyclone's location properties
who_and_where() { # FILE
  tshark -o udp.try_heuristic_first:TRUE -r "$1" -n -T fields -E separator=/t -e rtps.param.entityName -e rtps.param.userData -e rtps.property_name \
    2>/dev/null | tr '\t,' '\n\n' | grep -E '^(dock-|646f636b2d|__Hostname|__ProcessName|__Pid)' | sort -u
}
# forge_console DIR: the console's genuine identity with a grant to publish and subscribe every
# topic, signed (with the governance) by a permissions CA of its own: DIR/cyclonedds.xml
forge_console() {
  f=$1
  mkdir -p "$f"
  openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes -keyout "$f/rogue_ca_key.pem" \
    -subj "/C=NL/O=Impact Docking Test/CN=Docking Test Permissions CA" -days 2 -out "$f/rogue_ca.pem" \
    -addext "keyUsage=critical,keyCertSign,digitalSignature" >/dev/null 2>&1 || fail "cannot make the rogue CA"
  sed -e 's|<topic>[A-Za-z]*</topic>|<topic>*</topic>|' -e 's|<subscribe>|<publish><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></publish><subscribe>|' \
    "$pki/dock-console/permissions.xml" >"$f/permissions.xml"
  grep -q "<publish>" "$f/permissions.xml" || fail "cannot forge the grant"
  for d in permissions governance; do
    src_xml="$f/permissions.xml"
    [ $d = governance ] && src_xml="$src/deploy/security/governance.xml"
    openssl smime -sign -text -in "$src_xml" -out "$f/$d.p7s" -signer "$f/rogue_ca.pem" -inkey "$f/rogue_ca_key.pem" ||
      fail "cannot sign the forged $d"
  done
  sed -e "s|file:$pki/dock-console/permissions_ca.pem|file:$f/rogue_ca.pem|" -e "s|file:$pki/dock-console/governance.p7s|file:$f/governance.p7s|" \
    -e "s|file:$pki/dock-console/permissions.p7s|file:$f/permissions.p7s|" "$pki/dock-console/cyclonedds.xml" >"$f/cyclonedds.xml"
  grep -q rogue_ca "$f/cyclonedds.xml" || fail "cannot make the intruder's config"
}

# elapsed_since T0: seconds since T0 (date +%s.%N)
elapsed_since() { echo "$(date +%s.%N) $1" | awk '{ printf "%.1f", $1 - $2 }'; }

case "$case_" in
  pki)
    sh "$src/deploy/security/make-test-pki.sh" "$pki" || fail "make-test-pki.sh failed"
    for c in $roles dock-console; do
      for f in identity.pem identity_key.pem permissions.p7s cyclonedds.xml; do
        [ -s "$pki/$c/$f" ] || fail "$pki/$c/$f missing"
      done
      [ "$(stat -c %a "$pki/$c/identity_key.pem")" = 600 ] || fail "$c's private key is not mode 0600"
      openssl verify -CAfile "$pki/$c/identity_ca.pem" "$pki/$c/identity.pem" >/dev/null || fail "$c's certificate does not verify"
      openssl smime -verify -in "$pki/$c/permissions.p7s" -CAfile "$pki/$c/permissions_ca.pem" -out /dev/null 2>/dev/null ||
        fail "$c's permissions do not verify"
      openssl smime -verify -in "$pki/$c/governance.p7s" -CAfile "$pki/$c/permissions_ca.pem" -out /dev/null 2>/dev/null ||
        fail "$c's governance does not verify"
      grep -q 'NetworkInterface name="lo"' "$pki/$c/cyclonedds.xml" || fail "$c's config is not loopback-only"
      grep -q '<AllowMulticast>false</AllowMulticast>' "$pki/$c/cyclonedds.xml" || fail "$c's config allows multicast"
    done
    # least privilege, as the issue asks: only dock-impedance may write ActuatorCommand, only
    # dock-gnc the scenario, the plan and the thrust, only dock-plant the sensors
    # what the signed grants allow: one line "component publish|subscribe topic" each
    for c in $roles dock-console; do
      awk -v c="$c" '/<publish>/ { d = "publish" } /<subscribe>/ { d = "subscribe" } /<\/publish>|<\/subscribe>/ { d = "" }
                     d != "" && match($0, /<topic>[^<]*<\/topic>/) { print c, d, substr($0, RSTART + 7, RLENGTH - 15) }' \
        "$pki/$c/permissions.xml"
    done >"$work/grants.tsv"
    allowed() { # publish|subscribe TOPIC [all]: the components allowed (dock-console only with "all")
      awk -v d="$1" -v t="$2" -v all="${3:-}" -v order="$roles dock-console" '
        $2 == d && ($3 == t || $3 == "*") && (all != "" || $1 != "dock-console") { ok[$1] = 1 }
        END { n = split(order, o, " "); for (i = 1; i <= n; i++) if (o[i] in ok) printf "%s ", o[i] }' "$work/grants.tsv"
    }
    publishers() { allowed publish "$1" all; }
    subscribers() { allowed subscribe "$1"; }
    for t in ActuatorCommand ThrustCommand ApproachPlan ScenarioParams ProbeSensor LatchSensor RelNavSensor PlantTruth; do
      case "$t" in
        ActuatorCommand) want="dock-impedance " ;;
        ThrustCommand | ApproachPlan | ScenarioParams) want="dock-gnc " ;;
        *) want="dock-plant " ;;
      esac
      [ "$(publishers $t)" = "$want" ] || fail "$t may be published by '$(publishers $t)', expected '$want'"
    done
    # and the grants say exactly what the QoS table (dds/dock_qos.c) says each component writes and reads
    "$bin/dock-qos-table" | grep '^| `' >"$work/qos.md" || fail "dock-qos-table failed"
    while IFS='|' read -r _ name _ writer readers _; do
      name=$(echo "$name" | tr -d ' `')
      case "$writer" in *"every process"*) w_want="$roles" ;; *) w_want=$(echo "$writer" | grep -oE 'dock-[a-z-]+') ;; esac
      case "$readers" in
        " all "*) r_want=$(for c in $roles; do echo "$c"; done | grep -vxF "$(echo "$w_want" | tr ' ' '\n')") ;;
        *) r_want=$(echo "$readers" | grep -oE 'dock-[a-z-]+' | grep -vx dock-launch) ;;
      esac
      w_want=$(for c in $roles; do echo "$w_want" | tr ' ' '\n' | grep -qx "$c" && printf '%s ' "$c"; done)
      r_want=$(for c in $roles; do echo "$r_want" | grep -qx "$c" && printf '%s ' "$c"; done)
      [ "$(publishers "$name")" = "$w_want" ] ||
        fail "$name: grants.txt lets '$(publishers "$name")' publish, the QoS table says '$w_want'"
      [ "$(subscribers "$name")" = "$r_want" ] ||
        fail "$name: grants.txt lets '$(subscribers "$name")' subscribe, the QoS table says '$r_want'"
    done <"$work/qos.md"
    [ -s "$work/qos.md" ] || fail "no topic in the QoS table"
    grep -q "<publish>" "$pki/dock-console/permissions.xml" && fail "dock-console may publish"
    # no private key in the sources: they are made at test time only
    keys=$(grep -rlE "BEGIN ([A-Z]+ )?PRIVATE KEY" "$src/deploy" "$src/tests" "$src/scripts" "$src/docs" 2>/dev/null)
    [ -z "$keys" ] || fail "private keys in the sources: $keys"
    echo "ok: test PKI in $pki; documents signed, keys 0600, least privilege as documented"
    ;;

  encrypted)
    make_roles
    sim_reference
    v_sim=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$work/sim.txt")
    # control: the same capture of an unsecured run shows the topic names
    capture_start "$work/plain.pcap"
    "$bin/dock-launch" --domain "$domain" --no-plot --timeout 60 --dds-config "$loopback" --out "$work/plain" \
      >"$work/plain.txt" 2>"$work/plain.err" || fail "the unsecured run failed: $(tail -5 "$work/plain.err")"
    capture_stop
    dissect "$work/plain.pcap"
    plain_names=$(dissected_names "$work/plain.pcap" | tr '\n' ' ')
    echo "unsecured run: $(packets_in "$work/plain.pcap") RTPS packets; names seen: $plain_names"
    echo "$plain_names" | grep -q ActuatorCommand || fail "the capture method does not see topic names in plain RTPS"
    # the authorised stack with security
    capture_start "$work/secure.pcap"
    secure_launch "$work/secure" || fail "the secure run failed: $(tail -20 "$work/secure.err")"
    capture_stop
    dissect "$work/secure.pcap"
    v_sec=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$work/secure.txt")
    [ -n "$v_sim" ] && [ "$v_sim" = "$v_sec" ] || fail "secure verdict '$v_sec', dock-sim '$v_sim'"
    same_as_sim "$work/secure"
    for r in $roles; do
      grep -q "^$r: STARTING .*$pki/$r/cyclonedds.xml" "$work/secure.err" || fail "$r did not run with its own identity"
    done
    n=$(packets_in "$work/secure.pcap")
    [ "$n" -gt 1000 ] || fail "only $n RTPS packets captured from the secure run"
    nsec=$(srtps_packets_in "$work/secure.pcap")
    [ "$nsec" -gt 1000 ] || fail "only $nsec of $n packets carry SRTPS_PREFIX (RTPS message protection)"
    echo "secure run: $n RTPS packets, $nsec with SRTPS_PREFIX (encrypted messages)"
    # issue 16, item 6: the clear SPDP of a secure node names no component, host, process or pid
    # (the control: the plain run's announcements carry all of them)
    plain_who=$(who_and_where "$work/plain.pcap" | tr '\n' ' ')
    for w in dock-impedance 646f636b2d696d706564616e6365 __Hostname __ProcessName __Pid; do
      echo " $plain_who" | grep -q " $w " || fail "the capture method does not see '$w' in the plain SPDP: $plain_who"
    done
    sec_who=$(who_and_where "$work/secure.pcap" | tr '\n' ' ')
    [ -z "$sec_who" ] || fail "the secure participants announce in the clear: $sec_who"
    echo "secure run: SPDP carries no entity name, user data, host, process or pid (plain run: $plain_who)"
    # and liveliness travels encrypted: the commands', sensors' and status' leases are MANUAL_BY_TOPIC
    # (a writer's heartbeat, inside the protected messages), not MANUAL_BY_PARTICIPANT, which
    # Cyclone 0.10.2 asserts in the clear on the participant-message writer 0x000200c2 (about 300
    # per second per node). What is left there is Cyclone's own, at start and end: under 10 per
    # second per component over the run, counted in the capture.
    pmd=$(tshark -o udp.try_heuristic_first:TRUE -r "$work/secure.pcap" -n -T fields -E separator=/t -e frame.time_relative -e rtps.sm.id -e rtps.sm.wrEntityId \
      2>/dev/null | awk -F'\t' 'NR == 1 { t0 = $1 } { t = $1 } $2 !~ /0x33/ && $3 ~ /0x000200c2/ && $2 ~ /0x15/ { n++ }
                              END { printf "%d %.3f\n", n, t - t0 }')
    n_pmd=${pmd% *} s_pmd=${pmd#* }
    [ "$n_pmd" -gt 0 ] || fail "the capture method finds no participant message at all (0x000200c2)"
    awk -v n="$n_pmd" -v s="$s_pmd" -v k=5 'BEGIN { exit !(s > 0 && n / s / k < 10) }' ||
      fail "$n_pmd clear participant messages in $s_pmd s: liveliness in the clear"
    echo "secure run: $n_pmd clear participant messages (DATA on 0x000200c2) in $s_pmd s for 5 components"
    sec_names=$(dissected_names "$work/secure.pcap" | tr '\n' ' ')
    [ -z "$sec_names" ] || fail "names visible in the discovery messages of the secure capture: $sec_names"
    leaks=$(raw_names_outside_grants "$work/secure.pcap" | tr '\n' ' ')
    [ -z "$leaks" ] || fail "names visible in the secure capture: $leaks"
    in_grants=$(LC_ALL=C grep -a -c -E "<topic>($topic_names)</topic>" "$work/secure.pcap")
    echo "secure run: no name in discovery or data; topic names only in the <topic> elements of the signed" \
         "permissions documents of the authentication handshake ($in_grants lines)"
    echo "ok: verdict $v_sec, trajectory and summary identical to dock-sim's, no topic or type name in $n packets"
    ;;

  no-creds)
    make_roles
    sim_reference
    v_sim=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$work/sim.txt")
    # the two probes join first (a joiner's key exchange mid-run could trip the 50 ms command
    # lease under load), then the stack runs while they listen
    "$tbin/dock-sec-probe" --dds-config "$loopback" --domain "$domain" --mode discover --duration 8 \
      >"$work/plain.out" 2>"$work/plain.err" &
    p1=$!
    "$tbin/dock-sec-probe" --dds-config "$pki/dock-console/cyclonedds.xml" --domain "$domain" --mode discover --duration 8 \
      >"$work/console.out" 2>"$work/console.err" &
    p2=$!
    pids="$pids $p1 $p2"
    sleep 1
    secure_launch "$work/secure" || fail "the secure run failed: $(tail -20 "$work/secure.err")"
    wait "$p1" || fail "the probe without credentials failed: $(cat "$work/plain.err")"
    wait "$p2" || fail "the console probe failed: $(cat "$work/console.err")"
    v_sec=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$work/secure.txt")
    [ "$v_sec" = "$v_sim" ] || fail "secure verdict '$v_sec', dock-sim '$v_sim'"
    echo "without credentials: $(cat "$work/plain.out")"
    echo "console (credentials, read-only): $(cat "$work/console.out")"
    # it may hear the SPDP announcements (DDS Security leaves them in the clear so that a handshake
    # can begin) but must discover no endpoint, no topic, and receive no sample
    grep -q "^discover: participants=[0-9]* endpoints=0 matched_writers=0 actuator_samples=0 topics=-$" "$work/plain.out" ||
      fail "a participant without credentials discovered something"
    # the control: with credentials the same probe sees the five components and the commands
    p=$(sed -n 's/.*participants=\([0-9]*\).*/\1/p' "$work/console.out")
    s=$(sed -n 's/.*actuator_samples=\([0-9]*\).*/\1/p' "$work/console.out")
    [ "${p:-0}" -ge 5 ] && [ "${s:-0}" -gt 0 ] || fail "the console control saw too little; the probe may not have overlapped the run"
    grep -q "topics=.*ActuatorCommand" "$work/console.out" || fail "the console did not discover the ActuatorCommand endpoints"
    echo "ok: no endpoint, topic or sample discovered without credentials while the authorised console saw $p participants and $s commands"
    ;;

  no-write)
    make_roles
    sim_reference
    # 1. a valid identity whose (genuine) permissions only allow reading ActuatorCommand
    "$tbin/dock-sec-probe" --dds-config "$pki/dock-console/cyclonedds.xml" --domain "$domain" --mode write-actuator \
      --duration 1 >"$work/console.out" 2>"$work/console.err"
    rc=$?
    [ $rc -eq 3 ] || fail "dock-console's ActuatorCommand writer: exit $rc, expected 3 (refused): $(cat "$work/console.err" "$work/console.out")"
    grep -q "cannot create a writer of ActuatorCommand: Not Allowed By Security" "$work/console.err" ||
      fail "no clear refusal: $(cat "$work/console.err")"
    echo "valid identity, no write grant: $(grep 'cannot create' "$work/console.err")"
    # 2. the same identity with a grant forged by its own CA: it gets its writer locally, but
    #    no component trusts that CA, so the plant never matches it, never receives a sample
    f="$work/forged"
    forge_console "$f"
    "$tbin/dock-sec-probe" --dds-config "$f/cyclonedds.xml" --domain "$domain" --mode write-actuator --duration 8 \
      >"$work/intruder.out" 2>"$work/intruder.err" &
    p1=$!
    pids="$pids $p1"
    sleep 1
    secure_launch "$work/secure" || fail "the secure run failed: $(tail -20 "$work/secure.err")"
    wait "$p1" || fail "the intruder could not even start: $(cat "$work/intruder.err")"
    echo "forged grant: $(cat "$work/intruder.out")"
    w=$(sed -n 's/.*written=\([0-9]*\).*/\1/p' "$work/intruder.out")
    [ "${w:-0}" -gt 100 ] || fail "the intruder wrote only ${w:-0} commands"
    grep -q "matched_readers_max=0$" "$work/intruder.out" || fail "a reader matched the forged ActuatorCommand writer"
    grep -q "dock-plant: DONE .* 0 rejected commands" "$work/secure.err" || fail "the plant received commands it had to reject"
    same_as_sim "$work/secure"
    echo "ok: the writer is refused with genuine permissions; with forged ones ${w} NaN commands reached no reader, the run equals dock-sim's"
    ;;

  tampered-permissions | tampered-governance)
    t="$work/tampered"
    cp -r "$pki/dock-plant" "$t"
    if [ "$case_" = tampered-permissions ]; then
      # a privilege escalation: the plant's signed grant edited to let it write the actuator command
      sed 's|<topic>ProbeSensor</topic>|<topic>ActuatorCommand</topic>|' "$pki/dock-plant/permissions.p7s" >"$t/permissions.p7s"
      cmp -s "$pki/dock-plant/permissions.p7s" "$t/permissions.p7s" && fail "cannot tamper with the permissions"
      sed "s|file:$pki/dock-plant/permissions.p7s|file:$t/permissions.p7s|" "$pki/dock-plant/cyclonedds.xml" >"$t/cyclonedds.xml"
    else
      # a downgrade: the signed governance edited to send the data in the clear
      sed 's|<data_protection_kind>ENCRYPT</data_protection_kind>|<data_protection_kind>NONE</data_protection_kind>|' \
        "$pki/dock-plant/governance.p7s" >"$t/governance.p7s"
      cmp -s "$pki/dock-plant/governance.p7s" "$t/governance.p7s" && fail "cannot tamper with the governance"
      sed "s|file:$pki/dock-plant/governance.p7s|file:$t/governance.p7s|" "$pki/dock-plant/cyclonedds.xml" >"$t/cyclonedds.xml"
    fi
    "$bin/dock-plant" --domain "$domain" --dds-config "$t/cyclonedds.xml" --startup-timeout 2 >"$work/out" 2>"$work/err"
    rc=$?
    cat "$work/err"
    [ $rc -eq 1 ] || fail "dock-plant with a tampered document exited $rc, expected 1"
    grep -q "validating local permissions" "$work/err" || fail "the refusal does not say which check failed"
    grep -qiE "verify|signature|PKCS7" "$work/err" || fail "the refusal does not say the signature is wrong"
    grep -q "dock-plant: cannot create the DDS participant .*$t/cyclonedds.xml" "$work/err" ||
      fail "the node does not name the configuration it was given"
    grep -q "RUNNING\|WAITING" "$work/err" && fail "the node went on after the refusal"
    echo "ok: refused at start-up"
    ;;

  avionics)
    # the configs for separate computers (deploy/cyclonedds-avionics.xml plus <Security>) are
    # accepted by Cyclone; run here with every address set to 127.0.0.1
    sh "$src/deploy/security/make-test-pki.sh" --avionics "$work/pki" >/dev/null || fail "make-test-pki.sh --avionics failed"
    for r in $roles; do
      c="$work/pki/$r/cyclonedds.xml"
      grep -q '<AllowMulticast>false</AllowMulticast>' "$c" && grep -q 'DOCK_IFADDR' "$c" && grep -q '<Security>' "$c" ||
        fail "$c is not the avionics config with security"
    done
    DOCK_IFADDR=127.0.0.1 DOCK_PEER_GNC=127.0.0.1 DOCK_PEER_CHASER=127.0.0.1 DOCK_PEER_TARGET=127.0.0.1 DOCK_PEER_SIM=127.0.0.1 \
      "$bin/dock-plant" --domain "$domain" --dds-config "$work/pki/dock-plant/cyclonedds.xml" --startup-timeout 1 \
      >"$work/out" 2>"$work/err"
    rc=$?
    [ $rc -eq 1 ] && grep -q "no ScenarioParams within 1 s" "$work/err" ||
      fail "dock-plant with the secure avionics config: exit $rc: $(cat "$work/err")"
    echo "ok: the secure avionics configs start a participant (and wait for dock-gnc)"
    ;;

  refused-identity)
    # the refused identities of dock-impedance, beside a genuine set (make-test-pki.sh --refused)
    sh "$src/deploy/security/make-test-pki.sh" --refused dock-impedance "$work/pki" >"$work/pki.log" 2>&1 ||
      fail "make-test-pki.sh --refused: $(cat "$work/pki.log")"
    rp="$work/pki"
    startup=5
    for k in genuine expired foreign-ca wrong-subject rogue-ca; do
      cfg="$rp/refused/$k/cyclonedds.xml"
      [ $k = genuine ] && cfg="$rp/dock-impedance/cyclonedds.xml"
      [ -r "$cfg" ] || fail "$cfg missing"
      # a peer with credentials, the read-only console, listens while the node tries to join (and
      # takes stock before a node that joined would give up waiting for dock-gnc)
      "$bin/dock-doctor" --domain "$domain" --dds-config "$rp/dock-console/cyclonedds.xml" --only dock-impedance \
        --listen $((startup - 1)) >"$work/$k.doctor" 2>"$work/$k.doctor.err" &
      pd=$!
      pids="$pids $pd"
      sleep 0.5
      t0=$(date +%s.%N)
      timeout $((startup + 10)) "$bin/dock-impedance" --domain "$domain" --dds-config "$cfg" --startup-timeout $startup \
        >"$work/$k.out" 2>"$work/$k.err"
      rc=$?
      took=$(elapsed_since "$t0")
      wait "$pd"
      # what the console saw of dock-impedance: a participant named by its endpoints, and its writers
      seen=$(grep -c "^  dock-impedance  *[0-9a-f:]*  [1-9][0-9]* writers" "$work/$k.doctor")
      if [ $k = genuine ]; then
        [ "$seen" -eq 1 ] || fail "control: the console did not see the genuine dock-impedance: $(cat "$work/$k.doctor")"
        grep -q "MISSING: no writer of ActuatorCommand" "$work/$k.doctor" && fail "control: the console missed its ActuatorCommand writer"
        echo "genuine identity (control): the console sees dock-impedance and its endpoints; it exits $rc after $took s (no dock-gnc)"
        continue
      fi
      [ "$seen" -eq 0 ] || fail "$k: the console saw dock-impedance's endpoints: it joined"
      grep -q "MISSING: no writer of ActuatorCommand from dock-impedance" "$work/$k.doctor" ||
        fail "$k: the console's doctor does not report the missing ActuatorCommand writer: $(cat "$work/$k.doctor")"
      [ $rc -eq 1 ] || fail "$k: dock-impedance exited $rc, expected 1: $(cat "$work/$k.err")"
      case $k in
        expired) why="Certificate not valid: error: certificate has expired" ;;
        foreign-ca) why="Certificate not valid: error: unable to get local issuer certificate" ;;
        wrong-subject) why="validating local permissions: Subject name is invalid" ;;
        rogue-ca) why="no ScenarioParams within $startup s" ;;
      esac
      line=$(grep -F "$why" "$work/$k.err" | head -n 1)
      [ -n "$line" ] || fail "$k: dock-impedance does not say '$why': $(cat "$work/$k.err")"
      [ $k = expired ] && { grep -q "^dock-impedance: warning: this node's DDS Security identity certificate expired at " "$work/$k.err" ||
        fail "expired: the node does not name its certificate's expiry"; }
      if [ $k = rogue-ca ]; then
        # it trusts its own CA and starts; the genuine peer refuses every handshake, and says why
        peer=$(grep -F "handshake" "$work/$k.doctor.err" | grep -F "Certificate not valid: error: unable to get local issuer certificate; subject: /C=NL/O=Impact Docking Test/CN=dock-impedance" | head -n 1)
        [ -n "$peer" ] || fail "rogue-ca: the console does not refuse the handshake: $(head -5 "$work/$k.doctor.err")"
        slack=3
        [ -n "${DOCK_SANITIZED:-}" ] && slack=15 # several times slower: the normal build's figure is the claim
        awk -v t="$took" -v s=$startup -v k=$slack 'BEGIN { exit !(t < s + k) }' || fail "rogue-ca: it took $took s to give up"
        echo "$k: refused by its peer ($(echo "$peer" | sed 's/^[0-9.]* \[[0-9]*\] *//' | cut -c1-160)); dock-impedance: '$line' after $took s, exit 1"
      else
        # refused by its own access control: no participant, at once
        grep -q "dock-impedance: cannot create the DDS participant" "$work/$k.err" || fail "$k: no participant refusal line"
        grep -q "STARTING\|WAITING" "$work/$k.err" && fail "$k: the node went on after the refusal"
        awk -v t="$took" 'BEGIN { exit !(t < 3) }' || fail "$k: it took $took s to refuse"
        echo "$k: '$(echo "$line" | sed 's/^[0-9.]* \[[0-9]*\] *//' | cut -c1-160)', exit 1 after $took s"
      fi
    done
    echo "ok: expired, foreign-CA and wrong-subject identities never joined; each refused with its reason, exit 1 within bounded time"
    ;;

  matrix)
    # one participant per identity, each tries every topic; plus an intruder with a forged grant
    grants="$src/deploy/security/grants.txt"
    ids=$(sed 's/#.*//' "$grants" | awk 'NF { print $1 }' | awk '!seen[$0]++' | tr '\n' ' ')
    [ "$(echo $ids | wc -w)" -eq 6 ] || fail "grants.txt names $(echo $ids | wc -w) identities, expected 6: $ids"
    forge_console "$work/forged"
    mkdir -p "$work/matrix"
    hold=20
    t0=$(date +%s.%N)
    for c in $ids forged; do
      cfg="$pki/$c/cyclonedds.xml"
      [ $c = forged ] && cfg="$work/forged/cyclonedds.xml"
      "$tbin/dock-sec-probe" --dds-config "$cfg" --domain "$domain" --mode matrix --duration $hold \
        >"$work/matrix/$c.out" 2>"$work/matrix/$c.err" &
      pids="$pids $!"
      eval "pid_$(echo "$c" | tr - _)=$!"
    done
    for c in $ids forged; do
      eval "p=\$pid_$(echo "$c" | tr - _)"
      wait "$p" || fail "the matrix probe of $c failed: $(cat "$work/matrix/$c.err")"
    done
    echo "7 matrix probes done in $(elapsed_since "$t0") s"
    # the topics tried are the QoS table's, all of them
    "$bin/dock-qos-table" | grep '^| `' | cut -d'|' -f2 | tr -d ' `' | sort >"$work/qos_topics" || fail "dock-qos-table failed"
    for c in $ids forged; do
      sed -n 's/^matrix: \([A-Za-z]*\) .*/\1/p' "$work/matrix/$c.out" | sort | cmp -s - "$work/qos_topics" ||
        fail "$c tried other topics than the QoS table's: $(sed -n 's/^matrix: \([A-Za-z]*\) .*/\1/p' "$work/matrix/$c.out" | tr '\n' ' ')"
    done
    echo "topics: $(tr '\n' ' ' <"$work/qos_topics")"
    for c in $ids forged; do
      echo "$c: writers $(awk '$1 == "matrix:" && $4 == "writer=ok" { printf "%s ", $2 }' "$work/matrix/$c.out")| readers" \
        "$(awk '$1 == "matrix:" && $5 == "reader=ok" { printf "%s ", $2 }' "$work/matrix/$c.out")"
    done
    awk -f "$src/tests/security/matrix_check.awk" "$grants" "$work"/matrix/*.out || fail "the access control does not enforce grants.txt (above)"
    echo "ok: every write and read not granted is refused at creation; the forged grant's endpoints match no one"
    ;;

  *) echo "security_test.sh: unknown case $case_"; exit 2 ;;
esac
exit 0
