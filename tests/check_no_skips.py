#!/usr/bin/env python3
"""CI's backstop against silent skips (issue 23, item 4): read CTest's JUnit report and fail,
naming them, if any test was skipped, disabled or not run. A skipped test shows nothing, and CTest
counts it as passed.
Usage: check_no_skips.py JUNIT_XML      exit 0 if every test ran, 1 naming those that did not,
2 if the report is missing or unreadable (never a pass).
"""
import sys
import xml.etree.ElementTree as ET


def main():
    if len(sys.argv) != 2:
        print("usage: check_no_skips.py JUNIT_XML", file=sys.stderr)
        return 2
    try:
        cases = ET.parse(sys.argv[1]).getroot().iter("testcase")
    except (OSError, ET.ParseError) as e:
        print("check_no_skips.py: cannot read CTest's JUnit report %s: %s" % (sys.argv[1], e), file=sys.stderr)
        return 2
    ran, skipped = 0, []
    for c in cases:
        status = c.get("status", "")
        if c.find("skipped") is not None or status in ("notrun", "disabled"):
            s = c.find("skipped")
            skipped.append("%s (%s)" % (c.get("name"), (s.get("message") if s is not None else status) or status))
        else:
            ran += 1
    if ran == 0 and not skipped:
        print("check_no_skips.py: %s lists no test" % sys.argv[1], file=sys.stderr)
        return 2
    for s in skipped:
        print("SKIPPED under CI: %s" % s)
    if skipped:
        print("check_no_skips.py: %d of %d tests did not run (skips are failures in CI)" % (len(skipped), ran + len(skipped)))
        return 1
    print("check_no_skips.py: all %d tests ran, none skipped" % ran)
    return 0


sys.exit(main())
