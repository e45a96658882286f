"""RTPS on the wire, read from tshark's PDML: every endpoint's SEDP announcement and the
encapsulation of the user payloads. Used by dock-conformance (its type_on_the_wire check) and
by the interop wire test (tests/interop/wire_check.py): one reading of the capture.

An announcement is a dict: kind ("writer" or "reader"), guid (32 hex digits; its first 24 are
the participant), vendor, topic, type, keyed (from the entity kind: 0x02/0x07 with a key,
0x03/0x04 without), reliability, durability, history, deadline, liveliness, repr (the data
representations offered, first first: "XCDR1", "XCDR2").
"""
import xml.etree.ElementTree as ET

SEDP_WRITERS = {"0x000003c2": "writer", "0x000004c2": "reader"}  # publications, subscriptions
# How every capture is read: RTPS by its magic before any port's dissector. A participant's
# sending socket has an ephemeral source port, and Wireshark gives some of them to other protocols
# (a sanitized CI run's GNC sent from 41170, MANOLITO's): its RTPS then went undissected, and the
# kit found none of its announcements.
TSHARK_READ = ["-o", "udp.try_heuristic_first:TRUE"]
VENDORS = {"0x0110": "Eclipse Cyclone DDS", "0x010f": "eProsima Fast DDS"}
ENCAPSULATIONS = {"0x0000": "CDR_BE (XCDR1)", "0x0001": "CDR_LE (XCDR1)", "0x0006": "CDR2_BE", "0x0007": "CDR2_LE",
                  "0x0008": "D_CDR2_BE", "0x0009": "D_CDR2_LE", "0x000a": "PL_CDR2_BE", "0x000b": "PL_CDR2_LE"}
XCDR1_ENCAPSULATIONS = ("0x0000", "0x0001")
# entity kinds of application endpoints (RTPS 2.3, 9.3.1.2)
KEYED = {"0x02": True, "0x03": False, "0x07": True, "0x04": False}


def fields(e):
    """(name, show, value) of every descendant field, in order."""
    for f in e.iter("field"):
        yield f.get("name"), f.get("show"), f.get("value")


def data_submessages(path):
    """Each DATA submessage (rtps.sm.id 0x15): (vendor, writer entity id, [its descendant fields],
    the sending participant's GUID prefix, 24 hex digits)."""
    for _, pkt in ET.iterparse(path):
        if pkt.tag != "packet":
            continue
        for proto in pkt.iter("proto"):
            if proto.get("name") != "rtps":
                continue
            vendor = prefix = None
            for f in proto:
                if f.get("name") == "rtps.vendorId":
                    vendor = f.get("show")
                if f.get("name") == "rtps.guidPrefix.src":
                    prefix = f.get("value")
                if f.get("name") == "rtps.sm.id" and f.get("show") == "0x15":
                    fl = list(fields(f))
                    wr = next((s for n, s, _ in fl if n == "rtps.sm.wrEntityId"), None)
                    yield vendor, wr, fl, prefix
        pkt.clear()


def _ntp_ms(fl, after):
    """[ms] the first ntpTime after the parameter id `after`, as the QoS table writes it."""
    seen, sec = False, None
    for n, s, _ in fl:
        if n == "rtps.param.id" and s == after:
            seen = True
        elif seen and n == "rtps.param.ntpTime.sec":
            sec = int(s)
        elif seen and n == "rtps.param.ntpTime.fraction" and sec is not None:
            if sec == 0x7fffffff:
                return "infinite"
            return "%d ms" % round(sec * 1000 + int(s) / 2**32 * 1000)
    return "infinite"


def _announcement(kind, vendor, fl):
    get = lambda name: [s for n, s, _ in fl if n == name]
    ids = get("rtps.param.id")
    guid = next((v for n, _, v in fl if n == "rtps.param.endpoint_guid"), None)
    ek = next((s for n, s, _ in fl if n == "rtps.param.guid.entityKind" and s in KEYED), None)
    a = dict(kind=kind, guid=guid, vendor=VENDORS.get(vendor, vendor), topic=(get("rtps.param.topicName") or [None])[0],
             type=(get("rtps.param.typeName") or [None])[0], keyed=KEYED.get(ek))
    rk = get("rtps.reliability_kind")
    default_rel = 2 if kind == "writer" else 1  # RTPS defaults: a writer RELIABLE, a reader BEST_EFFORT
    a["reliability"] = "RELIABLE" if (int(rk[0], 16) if rk else default_rel) == 2 else "BEST_EFFORT"
    dk = get("rtps.durability")
    a["durability"] = {0: "VOLATILE", 1: "TRANSIENT_LOCAL", 2: "TRANSIENT", 3: "PERSISTENT"}[int(dk[0], 16) if dk else 0]
    hk, hd = get("rtps.history.kind"), get("rtps.history_depth")
    # history is not part of matching and not every vendor announces it (Fast DDS 2.9 does not)
    a["history"] = None if not hk and not hd else \
        "KEEP_ALL" if hk and int(hk[0], 16) == 1 else "KEEP_LAST %s" % (hd[0] if hd else "1")
    a["deadline"] = _ntp_ms(fl, "0x0023") if "0x0023" in ids else "infinite"
    lk = get("rtps.liveliness.kind")
    lkind = {0: "AUTOMATIC", 1: "MANUAL_BY_PARTICIPANT", 2: "MANUAL_BY_TOPIC"}[int(lk[0], 16) if lk else 0]
    a["liveliness"] = lkind + ", " + (_ntp_ms(fl, "0x001b") if "0x001b" in ids else "infinite")
    dr = get("rtps.param.data_representation")
    a["repr"] = [{"0": "XCDR1", "2": "XCDR2"}.get(x, x) for x in dr] or ["XCDR1"]  # absent: XCDR1 (RTPS default)
    return a


def announcements(sedp_pdml):
    """Every endpoint's newest announcement, by GUID (they are repeated to every reader)."""
    out = {}
    for vendor, wr, fl, _ in data_submessages(sedp_pdml):
        kind = SEDP_WRITERS.get(wr)
        if kind is None:
            continue
        a = _announcement(kind, vendor, fl)
        if a["topic"] and a["guid"]:  # without a topic: the dispose of an announcement
            out[a["guid"]] = a
    return out


def payload_encapsulations(user_pdml, enough=None):
    """{(vendor, participant prefix, topic): {encapsulation kind}} of the user payloads in PDML
    (a path or a stream; tshark names the topic from the announcements it has seen). With
    `enough` (a set of topics), it stops once each of them came 3 times: the caller can then stop
    tshark instead of dissecting a whole run."""
    enc, count = {}, {}
    for vendor, wr, fl, prefix in data_submessages(user_pdml):
        if wr is None or int(wr, 16) & 0xc0:
            continue  # built-in writers (SPDP, SEDP, participant messages)
        topic = next((s for n, s, _ in fl if n == "rtps.param.topicName"), None)
        kind = next((s for n, s, _ in fl if n == "rtps.param.serialize.encap_kind"), None)
        if topic and kind:
            enc.setdefault((VENDORS.get(vendor, vendor), prefix, topic), set()).add(kind)
            count[topic] = count.get(topic, 0) + 1
            if enough and all(count.get(t, 0) >= 3 for t in enough):
                break
    return enc
