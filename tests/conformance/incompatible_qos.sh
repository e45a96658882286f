#!/bin/sh
# A peer that breaks the contract is reported, not silently ignored: dock-impedance alone, facing
# a BEST_EFFORT ProbeSensor writer (its reader is RELIABLE), a VOLATILE ScenarioParams writer (its
# reader is TRANSIENT_LOCAL) and an ActuatorCommand reader asking for a 2 ms deadline (it offers
# the table's), logs each incompatible-QoS event with the policy, warns once half-way through its
# startup timeout, and dock-doctor explains each mismatch in one sentence and exits 1.
# Usage: incompatible_qos.sh BIN TBIN WORK DOMAIN
set -u
bin=$1 tbin=$2 work=$3 domain=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
"$bin/dock-impedance" --domain "$domain" --startup-timeout 4 2>"$work/impedance.err" &
imp=$!
"$tbin/dock-qos-offender" --domain "$domain" --duration 4 --best-effort --writer ProbeSensor \
  --volatile --writer ScenarioParams --deadline-ms 2 --reader ActuatorCommand 2>"$work/offender.err" &
off=$!
trap 'kill $imp $off 2>/dev/null; wait 2>/dev/null' EXIT
sleep 0.5
"$bin/dock-doctor" --domain "$domain" --listen 1.5 --only dock-impedance >"$work/doctor.out" 2>&1
drc=$?
wait $imp; irc=$?
wait $off
trap - EXIT
cat "$work/impedance.err"; echo; cat "$work/doctor.out"
fail=0
[ $drc -eq 1 ] || { echo "FAIL: dock-doctor exited $drc, expected 1"; fail=1; }
[ $irc -eq 1 ] || { echo "FAIL: dock-impedance exited $irc, expected 1 (no scenario)"; fail=1; }
for re in "QoS mismatch: the reader of ProbeSensor ignores a writer that offers less RELIABILITY than it requests \(RELIABLE\)" \
          "QoS mismatch: the reader of ScenarioParams ignores a writer that offers less DURABILITY than it requests \(TRANSIENT_LOCAL\)" \
          "QoS mismatch: the writer of ActuatorCommand does not serve a reader that requests more DEADLINE than it offers \(it offers [0-9]+ ms\)" \
          "warning: after 2 s no ScenarioParams yet \(expected from dock-gnc; matched writers: nobody\)" \
          "no ScenarioParams within 4 s on domain $domain: a writer appeared but its DURABILITY QoS does not match"; do
  grep -Eq "dock-impedance: $re" "$work/impedance.err" || { echo "FAIL: dock-impedance did not report /$re/"; fail=1; }
done
for re in "no match: RELIABILITY: the reader \(dock-impedance\) requests RELIABLE but the writer \(dock-qos-offender\) offers only BEST_EFFORT" \
          "no match: DURABILITY: the reader \(dock-impedance\) requests TRANSIENT_LOCAL but the writer \(dock-qos-offender\) offers only VOLATILE" \
          "no match: DEADLINE: the reader \(dock-qos-offender\) requests a sample every 2 ms but the writer \(dock-impedance\) promises only every [0-9]+ ms" \
          "PROBLEM: the writer of dock-qos-offender offers RELIABILITY BEST_EFFORT"; do
  grep -Eq "$re" "$work/doctor.out" || { echo "FAIL: dock-doctor did not explain /$re/"; fail=1; }
done
[ $fail -eq 0 ] && echo "ok: every mismatch reported by the component and explained by dock-doctor"
exit $fail
