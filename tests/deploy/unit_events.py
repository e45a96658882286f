"""The events a unit runner wrote (tests/deploy/unit_runner.py), for the checks beside it."""
import json
import os
import sys


def fail(why):
    """The check's verdict: one line naming the claim that fails, exit 1."""
    print(why)
    sys.exit(1)


def events_of(work, unit):
    """The events of unit LOGNAME's runner in WORK (WORK/LOGNAME.events), in order."""
    path = os.path.join(work, unit + ".events")
    if not os.path.exists(path):
        fail("no events of dock-%s's runner" % unit)
    return [json.loads(line) for line in open(path)]
