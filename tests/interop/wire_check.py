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
import sys
import xml.etree.ElementTree as ET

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

def fields(e):
    """(name, show) of every descendant field, in order."""
    for f in e.iter("field"):
        yield f.get("name"), f.get("show")

def submessages(path):
    """Each DATA submessage (rtps.sm.id 0x15): (vendor, writer entity id, [its descendant fields])."""
    for _, pkt in ET.iterparse(path):
        if pkt.tag != "packet": continue
        for proto in pkt.iter("proto"):
            if proto.get("name") != "rtps": continue
            vendor = None
            for f in proto:
                if f.get("name") == "rtps.vendorId": vendor = f.get("show")
                if f.get("name") == "rtps.sm.id" and f.get("show") == "0x15":
                    fl = list(fields(f))
                    wr = next((s for n, s in fl if n == "rtps.sm.wrEntityId"), None)
                    yield vendor, wr, fl
        pkt.clear()

def ntp_ms(fl, after):
    """[ms] the first ntpTime after the parameter id `after`."""
    seen = False
    sec = None
    for n, s in fl:
        if n == "rtps.param.id" and s == after: seen = True
        elif seen and n == "rtps.param.ntpTime.sec": sec = int(s)
        elif seen and n == "rtps.param.ntpTime.fraction" and sec is not None:
            if sec == 0x7fffffff: return "infinite"
            return "%d ms" % round(sec * 1000 + int(s) / 2**32 * 1000)
    return "infinite"

def announcement(fl):
    get = lambda name: [s for n, s in fl if n == name]
    ids = get("rtps.param.id")
    a = dict(topic=(get("rtps.param.topicName") or [None])[0], type=(get("rtps.param.typeName") or [None])[0])
    rk = get("rtps.reliability_kind")
    a["reliability"] = "RELIABLE" if (not rk or int(rk[0], 16) == 2) else "BEST_EFFORT"  # writer default RELIABLE
    dk = get("rtps.durability")
    a["durability"] = {0: "VOLATILE", 1: "TRANSIENT_LOCAL", 2: "TRANSIENT", 3: "PERSISTENT"}[int(dk[0], 16) if dk else 0]
    hk, hd = get("rtps.history.kind"), get("rtps.history_depth")
    # History is not part of matching and not every vendor announces it (Fast DDS 2.9 does not):
    # absent on the wire, it is not compared
    if not hk and not hd:
        a["history"] = None
    else:
        a["history"] = "KEEP_ALL" if hk and int(hk[0], 16) == 1 else "KEEP_LAST %s" % (hd[0] if hd else "1")
    a["deadline"] = ntp_ms(fl, "0x0023") if "0x0023" in ids else "infinite"
    lk = get("rtps.liveliness.kind")
    kind = {0: "AUTOMATIC", 1: "MANUAL_BY_PARTICIPANT", 2: "MANUAL_BY_TOPIC"}[int(lk[0], 16) if lk else 0]
    a["liveliness"] = kind + ", " + (ntp_ms(fl, "0x001b") if "0x001b" in ids else "infinite")
    dr = get("rtps.param.data_representation")
    a["repr"] = {"0": "XCDR1", "2": "XCDR2"}.get(dr[0], dr[0]) if dr else "XCDR1 (default)"
    return a

VENDORS = {"0x0110": "Eclipse Cyclone DDS", "0x010f": "eProsima Fast DDS"}

def main():
    sedp, user, doc = sys.argv[1:4]
    optional = [sys.argv[i + 1] for i, x in enumerate(sys.argv) if x == "--optional"]
    writers = [sys.argv[i + 1].split("=", 1) for i, x in enumerate(sys.argv) if x == "--writer"]
    table = doc_table(doc)
    bad = []
    seen = {}
    for vendor, wr, fl in submessages(sedp):
        if wr != "0x000003c2": continue
        a = announcement(fl)
        if not a["topic"]: continue  # a dispose/unregister of an announcement
        v = VENDORS.get(vendor, vendor)
        guid = next((s for n, s in fl if n == "rtps.param.endpoint_guid"), None)
        anns = seen.setdefault(a["topic"], {})
        anns[guid] = (v, a)  # each writer once (announcements are repeated to every reader)
    for topic, anns in sorted(seen.items()):
        for v, a in anns.values():
            print("%-16s %-26s %-8s %-16s %-12s deadline %-9s liveliness %-18s %s  (%s)" % (
                topic, a["type"], a["reliability"], a["durability"], a["history"] or "(history not announced)", a["deadline"],
                a["liveliness"], a["repr"], v))
            d = table.get(topic)
            if d is None:
                bad.append("%s: a writer of an undocumented topic (%s)" % (topic, v)); continue
            for k in ("type", "reliability", "durability", "history", "deadline", "liveliness"):
                if a[k] is not None and a[k] != d[k]:
                    bad.append("%s: the writer (%s) announces %s %s; docs/conformance.md says %s" % (topic, v, k, a[k], d[k]))
            if d["ext"] == "final" and not a["repr"].startswith("XCDR1"):
                bad.append("%s: the writer (%s) announces %s first; a @final type is written as XCDR1" % (topic, v, a["repr"]))
    for topic in table:
        if topic not in seen and topic not in optional:
            bad.append("%s: no writer announced it on the wire" % topic)
    for topic, vid in writers:
        v = VENDORS.get(vid, vid)
        if not any(wv == v for wv, _ in seen.get(topic, {}).values()):
            bad.append("%s: no writer of %s on the wire" % (topic, v))
    # the payloads: encapsulation per topic
    enc = {}
    for vendor, wr, fl in submessages(user):
        if wr is None or int(wr, 16) & 0xc0: continue  # built-in writers
        topic = next((s for n, s in fl if n == "rtps.param.topicName"), None)
        kind = next((s for n, s in fl if n == "rtps.param.serialize.encap_kind"), None)
        if topic and kind: enc.setdefault(topic, set()).add((VENDORS.get(vendor, vendor), kind))
    names = {"0x0000": "CDR_BE (XCDR1)", "0x0001": "CDR_LE (XCDR1)", "0x0006": "CDR2_BE", "0x0007": "CDR2_LE",
             "0x0008": "D_CDR2_BE", "0x0009": "D_CDR2_LE"}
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
