#!/usr/bin/env python3
"""RTPS wire check: the DATA submessages of a capture against docs/conformance.md.

usage: wire_check.py SEDP.pdml USERDATA.pdml CONFORMANCE.md [--optional TOPIC]... [--writer TOPIC=VENDOR]...
  --writer TOPIC=VENDOR  TOPIC must have a writer of VENDOR (a vendor id, e.g. 0x010f): the check of
                         a second vendor must not quietly become a check of one

SEDP.pdml: the packets of the SEDP publications writer (entity 0x000003c2); every DATA there is
one writer's announcement: topic, type, reliability, durability, history, deadline, liveliness,
data representation. USERDATA.pdml: packets with user DATA; their encapsulation (CDR_LE 0x0001
is XCDR1, what @final types use) per topic. Exits 1 with one line per discrepancy.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "tools"))
import dock_wire  # noqa: E402  the one reading of a capture (dock-conformance's too)


def doc_table(path):
    rows = {}
    inside = False
    for line in open(path):
        if "BEGIN dock-doctor --markdown" in line: inside = True; continue
        if "END dock-doctor --markdown" in line: break
        if inside and line.startswith("| `"):
            c = [x.strip().strip("`") for x in line.strip().strip("|").split("|")]
            rows[c[0]] = dict(type=c[1], ext=c[3], reliability=c[4], durability=c[5], history=c[6],
                              deadline=c[7], liveliness=c[8], writers=c[9])
    return rows

def main():
    sedp, user, doc = sys.argv[1:4]
    optional = [sys.argv[i + 1] for i, x in enumerate(sys.argv) if x == "--optional"]
    writers = [sys.argv[i + 1].split("=", 1) for i, x in enumerate(sys.argv) if x == "--writer"]
    table = doc_table(doc)
    bad = []
    seen = {}
    for a in dock_wire.announcements(sedp).values():
        if a["kind"] == "writer":
            seen.setdefault(a["topic"], {})[a["guid"]] = (a["vendor"], a)
    for topic, anns in sorted(seen.items()):
        for v, a in anns.values():
            print("%-16s %-26s %-8s %-16s %-12s deadline %-9s liveliness %-18s %s  (%s)" % (
                topic, a["type"], a["reliability"], a["durability"], a["history"] or "(history not announced)", a["deadline"],
                a["liveliness"], a["repr"][0], v))
            d = table.get(topic)
            if d is None:
                bad.append("%s: a writer of an undocumented topic (%s)" % (topic, v)); continue
            for k in ("type", "reliability", "durability", "history", "deadline", "liveliness"):
                if a[k] is not None and a[k] != d[k]:
                    bad.append("%s: the writer (%s) announces %s %s; docs/conformance.md says %s" % (topic, v, k, a[k], d[k]))
            if d["ext"] == "final" and a["repr"][0] != "XCDR1":
                bad.append("%s: the writer (%s) announces %s first; a @final type is written as XCDR1" % (topic, v, a["repr"][0]))
    for topic in table:
        if topic not in seen and topic not in optional:
            bad.append("%s: no writer announced it on the wire" % topic)
    for topic, vid in writers:
        v = dock_wire.VENDORS.get(vid, vid)
        if not any(wv == v for wv, _ in seen.get(topic, {}).values()):
            bad.append("%s: no writer of %s on the wire" % (topic, v))
    # the payloads: encapsulation per topic
    enc = {}
    for (v, _, topic), kinds in dock_wire.payload_encapsulations(user).items():
        enc.setdefault(topic, set()).update((v, k) for k in kinds)
    names = dock_wire.ENCAPSULATIONS
    for topic, kinds in sorted(enc.items()):
        print("payload %-16s %s" % (topic, ", ".join("%s from %s" % (names.get(k, k), v) for v, k in sorted(kinds))))
        for v, k in kinds:
            if table.get(topic, {}).get("ext") == "final" and k not in ("0x0000", "0x0001"):
                bad.append("%s: %s writes encapsulation %s; a @final type is XCDR1 (CDR_LE/CDR_BE)" % (topic, v, names.get(k, k)))
    for topic in table:
        if topic not in enc and topic not in optional:
            # a writer may exist and say nothing (e.g. FaultReport without a fault)
            print("note: %s: no payload in the capture" % topic)
    if not enc:
        bad.append("no payload at all in the capture")
    for b in bad: print("FAIL: " + b)
    return 1 if bad else 0

sys.exit(main())
