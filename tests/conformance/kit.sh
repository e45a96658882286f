#!/bin/sh
# dock-conformance on one candidate (issue 14, items 2 and 4), judged from its JUnit report:
# EXPECT "pass" wants every check passed and exit 0 (and WORDS in the report, unless -); EXPECT
# CHECK wants exit 1 with CHECK among the failed test cases and its message containing WORDS (the
# fault named). Environment variables
# given as NAME=VALUE before the candidate's role select a negative candidate's fault.
# $KIT_FLAGS: more flags for dock-conformance (--netns for a Fast DDS candidate, --set ...).
# $IOP_MISSING (the interop tests): Fast DDS is not installed, and the test fails saying so.
# Usage: kit.sh BIN TBIN WORK DOMAIN ROLE CANDIDATE TIME EXPECT WORDS [NAME=VALUE...]
set -u
bin=$1 tbin=$2 work=$3 domain=$4 role=$5 cand=$6 mode=$7 expect=$8 words=$9
shift 9
[ -n "${IOP_MISSING:-}" ] && { echo "FAIL: $IOP_MISSING"; exit 1; }
rm -rf "$work" "$work.xml" && mkdir -p "$(dirname "$work")" || exit 1
case $cand in /*) ;; *) cand=$tbin/$cand ;; esac
[ -x "$cand" ] || cand=$bin/$(basename "$cand")
# shellcheck disable=SC2086
env "$@" "$bin/dock-conformance" --role "$role" --candidate "$cand" --time "$mode" --domain "$domain" \
  --work "$work" --junit "$work.xml" ${KIT_FLAGS:-} >"$work.out" 2>&1
rc=$?
cat "$work.out"
/usr/bin/python3 - "$work.xml" "$rc" "$expect" "$words" <<'PY'
import sys
import xml.etree.ElementTree as ET
path, rc, expect, words = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
suite = ET.parse(path).getroot()
cases = {c.get("name"): c.find("failure") for c in suite.iter("testcase")}
failed = {n: f.get("message") for n, f in cases.items() if f is not None}
if len(cases) < 8:
    sys.exit("FAIL: %d test cases in the report, expected 8" % len(cases))
if int(suite.get("failures")) != len(failed):
    sys.exit("FAIL: the suite says %s failures, its test cases %d" % (suite.get("failures"), len(failed)))
if expect == "pass":
    if rc != 0 or failed:
        sys.exit("FAIL: exit %d, failed %s: the reference candidate must pass every check" % (rc, sorted(failed)))
    if words != "-" and words not in open(path).read():
        sys.exit("FAIL: every check passed, but the report does not say '%s'" % words)
    print("ok: every check passed (%d)" % len(cases))
else:
    if rc != 1 or expect not in failed or words not in failed[expect]:
        sys.exit("FAIL: exit %d, failed %s: expected %s to fail naming '%s'" % (rc, failed, expect, words))
    print("ok: %s caught the fault: %s" % (expect, failed[expect]))
PY
