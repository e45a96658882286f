#!/usr/bin/python3
"""dock-conformance: a candidate program in one role of the docking stack, checked against the
reference stack on this host (docs/conformance.md, "The kit").

It runs the reference stack with the candidate in the role (dock-launch --replace ROLE=...),
watches it from outside (dock-doctor during the run, dock-echo of ComponentHealth and FaultReport,
the recorder's recording.h5, the candidate's exit status) and runs dock-sim on the same scenario.
Each check is one JUnit test case; a failing one says what was expected and what was seen.
Exit status: 0 every check passed, 1 a check failed, 2 bad input.
"""
import argparse
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.realpath(__file__))
# dock_wire (the reading of RTPS captures): installed in share/impact_docking/python, in the
# build tree in share/python, in the source tree beside this file
for _d in ("../share/impact_docking/python", "../share/python", "."):
    if os.path.exists(os.path.join(HERE, _d, "dock_wire.py")):
        sys.path.insert(0, os.path.join(HERE, _d))
        break
import dock_wire  # noqa: E402
ROLES = ["dock-plant", "dock-gnc", "dock-impedance", "dock-latch-monitor", "dock-recorder"]
# a run long enough for the doctor to listen while it goes on (case F, then 6 s of settling)
DEFAULT_SCENARIO = ["--set", "settle_time=6"]


class Check:
    def __init__(self, name):
        self.name, self.failure, self.skipped, self.detail, self.seconds = name, None, None, "", 0.0
        self.vendor = None

    def judge(self, fn, *args):
        t0 = time.monotonic()
        fn(self, *args)
        self.seconds = time.monotonic() - t0
        return self

    def fail(self, expected, seen):
        self.fail_all([(expected, seen)])

    def fail_all(self, findings):
        """Fail with every (expected, seen) finding, in the order found."""
        self.failure = " | ".join("expected %s; seen %s" % f for f in findings)

    def skip(self, why):
        self.skipped = why


def parse_args(argv):
    p = argparse.ArgumentParser(prog="dock-conformance", description=__doc__.split("\n\n")[0])
    p.add_argument("--role", required=True, choices=ROLES, help="the role the candidate takes")
    p.add_argument("--candidate", required=True, help="the candidate program (given the role's flags, then --args)")
    p.add_argument("--args", default="", help="extra arguments for the candidate, one shell-quoted string")
    p.add_argument("--junit", required=True, help="the JUnit XML report to write (refused if it exists)")
    p.add_argument("--domain", type=int, default=85, help="DDS domain of the runs (default 85)")
    p.add_argument("--time", choices=["lockstep", "realtime"], default="lockstep", help="time mode (default lockstep)")
    p.add_argument("--tolerance", type=float, default=None,
                   help="compare the trajectory within this absolute tolerance instead of byte for byte "
                        "(a candidate whose law differs from the reference law)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="scenario parameter (see --help-params)")
    p.add_argument("--help-params", action="store_true", help="list every parameter with unit, default and valid range")
    p.add_argument("--netns", action="store_true",
                   help="run everything in a network namespace of the kit's own, with only its loopback up (a "
                        "candidate that may send beyond loopback, e.g. Fast DDS, which multicasts); needs root")
    p.add_argument("--no-capture", action="store_true",
                   help="do not capture the run with tshark (type_on_the_wire is then skipped); capturing on "
                        "the loopback interface needs root or CAP_NET_RAW")
    p.add_argument("--stall-recorder", type=float, default=0.0, metavar="S",
                   help="stop the reference dock-recorder (SIGSTOP) for S seconds once the plant runs, then "
                        "continue it: what a stalled recorder loses must not be blamed on the candidate (a test "
                        "of the kit itself)")
    p.add_argument("--work", default=None, help="folder for the runs (default: a new one under /tmp)")
    p.add_argument("--bin", default=HERE, help="where dock-launch, dock-sim, dock-doctor, dock-echo are (default: beside this)")
    p.add_argument("--contract", action="store_true", help="print every role's contract (docs/roles.md) and exit")
    p.add_argument("--matrix", nargs="+", metavar="JUNIT",
                   help="print the vendor-by-role matrix (docs/conformance.md) of these reports and exit")
    p.add_argument("--version", action="store_true", help="print the version and the git revision, and exit")
    return p.parse_args(argv)


def version(bin_dir):
    out = subprocess.run([os.path.join(bin_dir, "dock-launch"), "--version"], capture_output=True, text=True).stdout
    return out.replace("dock-launch", "dock-conformance", 1).strip()


def component_ids(bin_dir):
    """ComponentId's values, from the IDL the project installs (the one definition)."""
    for idl in (os.path.join(bin_dir, "..", "share", "impact_docking", "idl", "docking.idl"),
                os.path.join(bin_dir, "..", "share", "idl", "docking.idl")):
        if os.path.exists(idl):
            m = re.search(r"enum\s+ComponentId\s*\{([^}]*)\}", open(idl).read())
            names = [n.strip() for n in m.group(1).split(",")]
            return {n: i for i, n in enumerate(names)}, os.path.realpath(idl)
    sys.exit("dock-conformance: cannot find docking.idl beside %s (share/impact_docking/idl/)" % bin_dir)


def role_outputs(bin_dir, role):
    """The topics the role writes and their deadlines [ms] (None: infinite), from the QoS table."""
    outs = {}
    for r in qos_rows(bin_dir):
        if role in r["writer"]:
            m = re.match(r"(\d+) ms", r["deadline"])
            outs[r["topic"].strip("`")] = int(m.group(1)) if m else None
    return outs


def write_wrapper(prefix, candidate, extra):
    """PREFIX.sh, which dock-launch starts in the role: it runs the candidate with the role's flags
    and --args, records its pid (PREFIX.pid) and exit status (PREFIX.rc), judged from outside, and
    passes SIGTERM and SIGINT on."""
    path = prefix + ".sh"
    with open(path, "w") as f:
        f.write("#!/bin/sh\n%s %s \"$@\" &\npid=$!\necho $pid >%s\n"
                "trap 'kill -TERM $pid' TERM INT\nwait $pid; rc=$?\n"
                "while kill -0 $pid 2>/dev/null; do wait $pid; rc=$?; done\n"
                "echo $rc >%s\nexit $rc\n"
                % (shlex.quote(os.path.realpath(candidate)), " ".join(shlex.quote(x) for x in extra),
                   shlex.quote(prefix + ".pid"), shlex.quote(prefix + ".rc")))
    os.chmod(path, 0o755)
    return path


def wait_for(path, pattern, timeout_s):
    """Whether PATH holds PATTERN within TIMEOUT_S (looked at once at least)."""
    end = time.monotonic() + timeout_s
    while True:
        if os.path.exists(path) and re.search(pattern, open(path, errors="replace").read(), re.M):
            return True
        if time.monotonic() >= end:
            return False
        time.sleep(0.05)


def read_int(path):
    try:
        return int(open(path).read().strip())
    except (OSError, ValueError):
        return None


def candidate_name(work, role_id):
    """The participant name (user data) of whoever publishes the role's ComponentHealth: the
    candidate under its own name, which the doctor then judges as the role."""
    for e in jsonl(os.path.join(work, "echo.jsonl")):
        if e["topic"] == "ComponentHealth" and e["valid"] and e["sample"].get("component") == role_id:
            return e["writer"]
    return None


def stall_recorder(work, seconds):
    """--stall-recorder: the run's dock-recorder stopped for SECONDS once the plant runs."""
    if not wait_for(os.path.join(work, "launch.err"), r"^dock-plant: RUNNING", 30):
        return
    pids = os.path.join(work, "run", "launch.pids")
    wait_for(pids, r"^dock-recorder \d+$", 5)
    m = re.search(r"^dock-recorder (\d+)$", open(pids).read(), re.M) if os.path.exists(pids) else None
    if m is None:
        return
    os.kill(int(m.group(1)), signal.SIGSTOP)
    time.sleep(seconds)
    os.kill(int(m.group(1)), signal.SIGCONT)
    with open(os.path.join(work, "stall.txt"), "w") as f:
        f.write("dock-recorder (pid %s) stopped for %g s\n" % (m.group(1), seconds))


def run_stack(a, work, wrapper, scenario, doctor, role_id):
    """One run with the candidate in its role, in the existing folder WORK.
    @return (launch process, echo process, doctor rc or None)"""
    b = a.bin
    echo = subprocess.Popen([os.path.join(b, "dock-echo"), "--domain", str(a.domain), "--duration", "900",
                             "ComponentHealth", "FaultReport"], stdout=open(os.path.join(work, "echo.jsonl"), "w"),
                            stderr=open(os.path.join(work, "echo.err"), "w"))
    wait_for(os.path.join(work, "echo.err"), "read-only", 10)
    cmd = [os.path.join(b, "dock-launch"), "--domain", str(a.domain), "--no-plot", "--time", a.time, "--out",
           os.path.join(work, "run"), "--replace", "%s=%s" % (a.role, wrapper), "--startup-timeout", "15",
           "--step-timeout", "5", "--timeout", "300"] + scenario
    launch = subprocess.Popen(cmd, stdout=open(os.path.join(work, "launch.out"), "w"),
                              stderr=open(os.path.join(work, "launch.err"), "w"))
    if doctor and a.stall_recorder > 0:
        threading.Thread(target=stall_recorder, args=(work, a.stall_recorder), daemon=True).start()
    doctor_rc = None
    # while the run goes on; a run that does not start (an endpoint that matches nobody) is
    # listened to after 10 s, while its processes still wait for their matches
    if doctor:
        wait_for(os.path.join(work, "launch.err"), r"^dock-plant: RUNNING", 10)
        name = candidate_name(work, role_id) or a.role
        d = subprocess.run([os.path.join(b, "dock-doctor"), "--domain", str(a.domain), "--only", a.role, "--as", name,
                            "--listen", "1.5"], stdout=open(os.path.join(work, "doctor.out"), "w"),
                           stderr=subprocess.STDOUT)
        doctor_rc = d.returncode
    return launch, echo, doctor_rc


def finish(launch, echo, timeout_s=320):
    try:
        rc = launch.wait(timeout_s)
    except subprocess.TimeoutExpired:
        launch.kill()
        rc = launch.wait()
    time.sleep(0.5)  # the last health states (DONE) reach the echo
    echo.send_signal(signal.SIGTERM)
    echo.wait(10)
    return rc


def jsonl(path):
    import json
    out = []
    for line in open(path):
        try:
            out.append(json.loads(line))
        except ValueError:
            pass
    return out


def check_discovery(c, doctor_rc, work):
    out = open(os.path.join(work, "doctor.out")).read() if os.path.exists(os.path.join(work, "doctor.out")) else ""
    if doctor_rc != 0:
        probs = [l.strip() for l in out.splitlines() if "problem" in l.lower() or "missing" in l.lower()
                 or "incompatible" in l.lower() or "differs" in l.lower()]
        c.fail("every endpoint of the role present, with the QoS table's QoS, matched (dock-doctor exit 0)",
               "dock-doctor exit %d: %s" % (doctor_rc, "; ".join(probs[:4]) or out[-300:]))
    c.detail = out


def recorder_lost(run, topic, history, missing):
    """Whether the steps @missing of the candidate's @topic were lost to the recorder, not left
    unanswered: a lockstep plant runs period k only once the answers to sample k are in
    (ActuatorCommand, ThrustCommand, LatchStatus), so a complete run had every answer; a KEEP_LAST
    writer replaces what a recorder that stalls has not acknowledged (every writer of that history
    does, the reference components' too: in a sanitized CI run the recorder lost ActuatorCommand,
    ProbeSensor and RelNavSensor over the same steps), and the recorder reports those gaps."""
    import json
    try:
        rec = json.load(open(os.path.join(run, "recording.json")))
    except (OSError, ValueError):
        return False
    if rec.get("run_end") != "complete" or not history.startswith("KEEP_LAST"):
        return False
    gaps = rec.get("missing_samples", {}).get(topic) or rec.get("recording_h5", {}).get("topics", {}).get(topic, {})
    ranges = gaps.get("ranges", [])
    if gaps.get("ranges_truncated", True) or gaps.get("missing") != len(missing):
        return False
    return all(any(lo <= k <= hi for lo, hi in ranges) for k in missing)


def check_answers(c, a, run, sim, outputs):
    import h5py
    path = os.path.join(run, "recording.h5")
    if not os.path.exists(path):
        return c.fail("recording.h5 of the run", "none (the run did not end: see launch.err)")
    histories = {r["topic"].strip("`"): r["history"] for r in qos_rows(a.bin)}
    with h5py.File(path, "r") as h5:
        guided = re.search(r"^approach\s*=\s*guided", h5.attrs["scenario_ini"].decode(), re.M) is not None
        # the steps to answer: every step the plant published its sensors for, one per row of
        # its truth (the plant's own outputs: as many as dock-sim's rows when the law is the
        # reference one)
        if a.role == "dock-plant":
            rows = sum(1 for _ in open(os.path.join(sim, "trajectory.csv"))) - 1 if a.tolerance is None else \
                sum(1 for _ in open(os.path.join(run, "trajectory.csv"))) - 1
        else:
            # the rows of PlantTruth (its writer keeps all: the recorder gets every one) and the
            # sensors (a step asked and never answered has no row; the plant's KEEP_LAST sensors
            # may lose a sample at a slow recorder: a sanitized run lost 8 ProbeSensor)
            asked = set(int(x) for x in h5["PlantTruth"]["step"]) if "PlantTruth" in h5 else set()
            asked |= set(int(x) for x in h5["ProbeSensor"]["step"]) if "ProbeSensor" in h5 else set()
            rows = max(asked) + 1 if asked else 0
        lost = []
        for topic in outputs:
            if topic == "ThrustCommand" and not guided:
                continue  # GNC thrusts only in a guided approach (the QoS table's writer, when it does)
            if topic not in h5:
                return c.fail("a table %s in recording.h5" % topic, "none")
            t = h5[topic][:]
            t = t[t["refused"] == 0]
            if "step" not in t.dtype.names or topic in ("ComponentHealth", "FaultReport"):
                continue
            if topic in ("ScenarioParams", "ApproachPlan"):
                if len(t) != 1:
                    return c.fail("one %s sample" % topic, "%d" % len(t))
                continue
            steps = [int(s) for s in t["step"]]
            dup = len(steps) - len(set(steps))
            back = sum(1 for x, y in zip(steps, steps[1:]) if y < x)
            # in real time a step may be skipped; so may the plant's KEEP_LAST sensors at a slow
            # recorder (nobody waits for them there: the recorder's lag, not the plant's fault)
            lossy = a.time == "realtime" or (a.role == "dock-plant" and histories.get(topic, "").startswith("KEEP_LAST"))
            if lossy:
                if dup or back:
                    return c.fail("%s: each step at most once, in order" % topic, "%d twice, %d out of order" % (dup, back))
                continue
            if steps != list(range(rows)):
                missing = sorted(set(range(rows)) - set(steps))
                if not dup and not back and recorder_lost(run, topic, histories.get(topic, ""), missing):
                    lost.append("%s %d" % (topic, len(missing)))
                    continue
                return c.fail("%s: steps 0..%d, each once, in order (lockstep: step k in, step k out)" % (topic, rows - 1),
                              "%d samples, %d missing (first %s), %d twice" %
                              (len(steps), len(missing), missing[:1] or "-", dup))
    c.detail = "%d steps; %s" % (rows, ", ".join(outputs))
    if lost:
        c.detail += "; lost to a recorder that fell behind, answered all the same (the lockstep plant ran every " \
                    "row, and it waits for each answer; recording.json reports the gaps): " + ", ".join(lost)


def check_reference(c, a, run, sim):
    if a.time == "realtime":  # real time never repeats a run row for row: its verdict is dock-sim's
        import json
        try:
            v, w = json.load(open(os.path.join(run, "summary.json")))["verdict"], json.load(open(os.path.join(sim, "summary.json")))["verdict"]
        except (OSError, ValueError, KeyError) as e:
            return c.fail("summary.json of the run with a verdict", str(e))
        if v != w:
            return c.fail("dock-sim's verdict %s" % w, v)
        c.detail = "verdict %s, as dock-sim's" % v
        return
    for name in ("trajectory.csv", "summary.json"):
        p, q = os.path.join(run, name), os.path.join(sim, name)
        if not os.path.exists(p):
            return c.fail("%s of the run" % name, "none")
        if a.tolerance is None or name == "summary.json":
            if a.tolerance is None and open(p, "rb").read() != open(q, "rb").read():
                return c.fail("%s byte for byte dock-sim's (the reference law)" % name, "it differs (cmp %s %s)" % (p, q))
            continue
        rp, rq = open(p).read().splitlines(), open(q).read().splitlines()
        if len(rp) != len(rq):
            return c.fail("as many rows as dock-sim's (%d)" % (len(rq) - 1), "%d" % (len(rp) - 1))
        head = rq[0].split(",")
        for i, (x, y) in enumerate(zip(rp[1:], rq[1:])):
            for h, u, v in zip(head, x.split(","), y.split(",")):
                try:
                    d = abs(float(u) - float(v))
                except ValueError:
                    d = 0.0 if u == v else float("inf")
                if d > a.tolerance:
                    return c.fail("every value within %g of dock-sim's" % a.tolerance,
                                  "step %d, %s: %s against %s" % (i, h, u, v))
    c.detail = "byte for byte" if a.tolerance is None else "within %g" % a.tolerance


def check_health(c, work, role_id):
    states = [e["sample"].get("state") for e in jsonl(os.path.join(work, "echo.jsonl"))
              if e["topic"] == "ComponentHealth" and e["valid"] and e["sample"].get("component") == role_id]
    names = {0: "STARTING", 1: "WAITING", 2: "RUNNING", 3: "DONE", 4: "FAILED"}
    seen = [names.get(s, str(s)) for s in states]
    if "RUNNING" not in seen or "DONE" not in seen or seen.index("RUNNING") > len(seen) - 1 - seen[::-1].index("DONE"):
        return c.fail("ComponentHealth of the role: RUNNING, then DONE", "%s" % (seen or "none"))
    if "FAILED" in seen:
        return c.fail("no FAILED", "%s" % seen)
    c.detail = " ".join(seen)


def check_liveliness(c, a, work, run, role_id, outputs):
    """Every finding, not the first: a candidate that both lapses and answers late is told both
    (and a negative candidate's own fault is named even when a lapse also showed)."""
    findings = []
    faults = [e for e in jsonl(os.path.join(work, "echo.jsonl"))
              if e["topic"] == "FaultReport" and e["valid"] and e["sample"].get("active")
              and e["sample"].get("component") == role_id]
    if faults:
        s = faults[0]["sample"]
        findings.append(("no fault naming the role", "%d FaultReport(s), the first kind %s at step %s: %s"
                         % (len(faults), s.get("kind"), s.get("step"), s.get("detail"))))
    if a.time != "realtime":
        if findings:
            return c.fail_all(findings)
        c.detail = "no fault; deadlines are periods of real time (lockstep: not judged)"
        return
    # judged on the writers' source stamps (one host, one clock): the plant's successive samples
    # within their deadline; another role's answer within it of the sensor sample of its step
    import h5py
    worst = []
    with h5py.File(os.path.join(run, "recording.h5"), "r") as h5:
        sensor = {int(r["step"]): int(r["src_ns"]) for r in h5["ProbeSensor"][:]} if "ProbeSensor" in h5 else {}
        for topic, deadline in outputs.items():
            if deadline is None or topic not in h5 or "step" not in h5[topic].dtype.names:
                continue
            t = h5[topic][:]
            src = [int(x) for x in t["src_ns"]]
            gaps = [(y - x) / 1e6 for x, y in zip(src, src[1:])]
            # the pacer's own beat; another role's gaps follow the plant's (its answers are judged below)
            if a.role == "dock-plant" and gaps and max(gaps) > deadline:
                findings.append(("%s: successive samples within its %d ms deadline" % (topic, deadline),
                                 "%d gaps over it, the largest %.1f ms" % (sum(1 for g in gaps if g > deadline), max(gaps))))
            if a.role != "dock-plant" and sensor:
                lat = [(int(r["src_ns"]) - sensor[int(r["step"])]) / 1e6 for r in t if int(r["step"]) in sensor]
                late = [x for x in lat if x > deadline]
                if late:
                    findings.append(("%s: each answer within %d ms of its step's sensor sample" % (topic, deadline),
                                     "%d later, the latest %.1f ms" % (len(late), max(late))))
                worst.append("%s answers within %.1f ms" % (topic, max(lat) if lat else 0.0))
    if findings:
        return c.fail_all(findings)
    c.detail = "no fault; no gap over the deadline; " + ", ".join(worst)


# ---- The type on the wire: the candidate's announcements and payloads, from a capture ----

def domain_ports(domain):
    """The UDP ports of DOMAIN under the default port mapping (7400 + 250 d, 250 of them)."""
    lo = 7400 + 250 * domain
    return lo, lo + 249


def start_capture(a, work):
    """tshark on the loopback interface, RTPS of the kit's domain only. @return (process, None)
    or (None, why it could not start)."""
    if a.no_capture:
        return None, None
    if shutil.which("tshark") is None:
        return None, "tshark is not installed (the Debian package tshark)"
    lo, hi = domain_ports(a.domain)
    err = os.path.join(work, "tshark.err")
    proc = subprocess.Popen(["tshark", "-i", "lo", "-q", "-f", "udp portrange %d-%d and udp[8:4] == 0x52545053" % (lo, hi),
                             "-w", os.path.join(work, "rtps.pcapng")], stdout=subprocess.DEVNULL, stderr=open(err, "w"))
    if not wait_for(err, r"Capturing on", 15) or proc.poll() is not None:
        proc.kill()
        proc.wait()
        last = open(err, errors="replace").read().strip().splitlines()
        return None, "tshark could not capture on lo: %s" % (last[-1] if last else "no output")
    return proc, None


def stop_capture(proc):
    if proc is not None:
        time.sleep(0.3)  # the last packets
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def idl_types(idl_path):
    """{type name: (extensibility, [key members])} of every struct of the IDL files beside IDL_PATH."""
    types = {}
    for f in sorted(os.listdir(os.path.dirname(idl_path))):
        if not f.endswith(".idl"):
            continue
        text = re.sub(r"/\*.*?\*/|//[^\n]*", "", open(os.path.join(os.path.dirname(idl_path), f)).read(), flags=re.S)
        module = re.search(r"module\s+(\w+)", text).group(1)
        for ext, name, body in re.findall(r"@(final|appendable|mutable)\s+struct\s+(\w+)\s*\{(.*?)\};", text, re.S):
            types["%s::%s" % (module, name)] = (ext, re.findall(r"@key\s+\w+\s+(\w+)", body))
    return types


def candidate_prefix(work, role_id):
    """The GUID prefix (24 hex digits) of the participant that publishes the role's ComponentHealth."""
    for e in jsonl(os.path.join(work, "echo.jsonl")):
        if e["topic"] == "ComponentHealth" and e["valid"] and e["sample"].get("component") == role_id:
            return e.get("writer_guid", "")[:24] or None
    return None


def wire_faults(ann, table, types):
    """What is wrong with one announcement against the QoS table's type and the IDL."""
    row = table.get(ann["topic"])
    if row is None:
        return ["%s %s of a topic the table does not name" % (ann["topic"], ann["kind"])]
    faults = []
    want = row["type"].strip("`")
    if ann["type"] != want:
        faults.append("%s %s: type %s, the table's is %s" % (ann["topic"], ann["kind"], ann["type"], want))
    ext, keys = types.get(want, ("final", []))
    if ann["keyed"] is not None and ann["keyed"] != bool(keys):
        faults.append("%s %s: %s (entity kind), the IDL keys it on %s" %
                      (ann["topic"], ann["kind"], "keyed" if ann["keyed"] else "no key", ", ".join(keys) or "nothing"))
    if ext == "final" and ann["kind"] == "writer" and ann["repr"][0] != "XCDR1":
        faults.append("%s writer offers %s: a @final type is written as XCDR1" % (ann["topic"], "/".join(ann["repr"])))
    if ext == "final" and ann["kind"] == "reader" and "XCDR1" not in ann["repr"]:
        faults.append("%s reader accepts only %s: a @final type comes as XCDR1" % (ann["topic"], "/".join(ann["repr"])))
    return faults


def check_wire(c, a, work, role_id, idl):
    cap = os.path.join(work, "rtps.pcapng")
    prefix = candidate_prefix(work, role_id)
    if prefix is None:
        return c.fail("the role's ComponentHealth writer, to find the candidate's participant on the wire", "none")
    sedp = os.path.join(work, "sedp.pdml")
    with open(sedp, "w") as out:
        subprocess.run(["tshark", "-r", cap] + dock_wire.TSHARK_READ + ["-Y", "rtps.sm.wrEntityId == 0x000003c2 || rtps.sm.wrEntityId == 0x000004c2",
                        "-T", "pdml"], stdout=out, stderr=subprocess.DEVNULL)
    mine = [x for x in dock_wire.announcements(sedp).values() if x["guid"][:24] == prefix]
    if not mine:
        return c.fail("the candidate's endpoints announced on the wire (participant %s)" % prefix, "none in %s" % cap)
    c.vendor = mine[0]["vendor"]  # the matrix's vendor column (RTPS vendor id)
    table = {r["topic"].strip("`"): r for r in qos_rows(a.bin)}
    types = idl_types(idl)
    faults = [f for x in mine for f in wire_faults(x, table, types)]
    # the payloads of its writers: tshark is stopped once each topic came a few times
    written = {x["topic"] for x in mine if x["kind"] == "writer"}
    colon = ":".join(prefix[i:i + 2] for i in range(0, 24, 2))
    p = subprocess.Popen(["tshark", "-r", cap] + dock_wire.TSHARK_READ + ["-Y", "rtps.guidPrefix.src == %s && rtps.param.serialize.encap_kind" % colon,
                          "-T", "pdml"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    enc = dock_wire.payload_encapsulations(p.stdout, written)
    p.kill()
    p.wait()
    seen = {}
    for (_, _, topic), kinds in enc.items():
        seen.setdefault(topic, set()).update(kinds)
    for topic, kinds in sorted(seen.items()):
        ext = types.get(table.get(topic, {}).get("type", "").strip("`"), ("final", []))[0]
        bad = [k for k in kinds if k not in dock_wire.XCDR1_ENCAPSULATIONS]
        if ext == "final" and bad:
            faults.append("%s payload %s: a @final type is XCDR1 (CDR_LE or CDR_BE)" %
                          (topic, ", ".join(dock_wire.ENCAPSULATIONS.get(k, k) for k in bad)))
    if faults:
        return c.fail("each of the candidate's endpoints with the table's type name, the IDL's key and XCDR1 (@final)",
                      "; ".join(faults[:4]))
    c.detail = "%s (%s): %s; payloads %s" % (mine[0]["vendor"], prefix, ", ".join(sorted(
        "%s %s %s%s %s" % (x["topic"], x["kind"], x["type"], " keyed" if x["keyed"] else "", x["repr"][0]) for x in mine)),
        ", ".join("%s %s" % (t, "/".join(sorted(dock_wire.ENCAPSULATIONS.get(k, k) for k in ks))) for t, ks in sorted(seen.items()))
        or "none seen")


def id_name(role):
    """The role's ComponentId name: dock-latch-monitor is LATCH_MONITOR."""
    return role.replace("dock-", "").replace("-", "_").upper()


def qos_rows(bin_dir):
    """The QoS table as dicts by column (dock-qos-table)."""
    table = subprocess.run([os.path.join(bin_dir, "dock-qos-table")], capture_output=True, text=True, check=True).stdout
    head, rows = None, []
    for line in table.splitlines():
        cells = [c.strip() for c in line.split("|")][1:-1]
        if head is None and "topic" in cells:
            head = cells
        elif head and cells and cells[0].startswith("`"):
            rows.append(dict(zip(head, cells)))
    return rows


def contract(bin_dir):
    """docs/roles.md: each role's contract, from the QoS table, the IDL and the role's own --help."""
    ids, idl_path = component_ids(bin_dir)
    idl = open(idl_path).read()
    states = [x.strip() for x in re.search(r"enum\s+HealthState\s*\{([^}]*)\}", idl).group(1).split(",")]
    rows = qos_rows(bin_dir)
    cols = ["topic", "type", "reliability", "durability", "history", "deadline", "liveliness"]
    out = ["# The role contract: what a component must do to take a role", "",
           "Generated by `dock-conformance --contract` from the QoS table (`dock-qos-table`), the IDL",
           "(`share/impact_docking/idl/docking.idl`) and each reference program's `--help`; the test",
           "`conformance_roles_doc_matches_code` fails if this page and those drift. `dock-launch",
           "--replace ROLE=PATH` runs PATH in a role with the role's flags; `dock-conformance` checks it",
           "(docs/conformance.md, \"The kit\").", "",
           "## Every role", "",
           "- **ComponentHealth**: publish the role's instance (`component` = its ComponentId) in the states "
           "%s: %s before the run can start (the plant's start gate waits for every role's), %s at a clean "
           "end, %s on a failure." % (", ".join(states), states[2], states[3], states[4]),
           "- **Health from the writer's participant**: ComponentHealth is written from the participant that "
           "writes the role's outputs, from its first state on. A reader of a RELIABLE VOLATILE topic (%s) "
           "does not start until its writer's participant has delivered a ComponentHealth sample to it: without "
           "multicast, that proves the writer has matched the reader too, so nothing written from step 0 on is "
           "lost to it (`dds/dock_answer_gate.h`). A writer not heard from within min(5 s, half the start-up "
           "timeout) holds the start no longer; it is named in a warning, and what it writes before its match "
           "is lost." % ", ".join(
               r["topic"] for r in rows if r["reliability"] == "RELIABLE" and r["durability"] == "VOLATILE"),
           "- **Lockstep**: each sample of step k of the topic the role answers is answered by its outputs of "
           "step k, once, in order; the plant waits for the answer before step k + 1. In real time each answer "
           "comes within the topic's deadline of its step's sensor sample.",
           "- **Liveliness**: a MANUAL_BY_TOPIC topic is asserted by each write and, while idle, at least once "
           "per lease (the reference nodes assert at a tenth of it).",
           "- **End**: on the plant's dispose of its sensor instances the role ends by itself with exit status 0; "
           "on SIGTERM or SIGINT with 3; 1 on a failure; 2 on bad input.", ""]
    for role in ROLES:
        helptext = subprocess.run([os.path.join(bin_dir, role), "--help"], capture_output=True, text=True).stdout
        lines = helptext.splitlines()
        out += ["## %s (ComponentId %s = %d)" % (role, id_name(role), ids[id_name(role)]), "",
                lines[1] if len(lines) > 1 else "", ""]
        for what, col in (("Writes", "writer"), ("Reads", "readers")):
            mine = [r for r in rows if role in r[col] or (col == "readers" and r[col] == "all" and role not in r["writer"])]
            out += ["%s:" % what, "", "| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
            out += ["| " + " | ".join(r[c] for c in cols) + " |" for r in mine]
            out.append("")
        out += ["Its flags (`%s --help`):" % role, "", "```"] + lines[2:] + ["```", ""]
    return "\n".join(out)


def reap_stale_netns():
    """Delete the kit's namespaces left by a kit killed outright (its finally never ran): named
    dock-kit-DOMAIN-PID, stale when no process PID is left. A live kit's are never touched."""
    listed = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split("\n")
    for name in (line.split(" ")[0] for line in listed):
        m = re.fullmatch(r"dock-kit-\d+-(\d+)", name)
        if m and not os.path.exists("/proc/%s" % m.group(1)):
            print("dock-conformance: removing the stale namespace %s (its kit is gone)" % name, file=sys.stderr)
            subprocess.run(["ip", "netns", "del", name])


def in_netns(argv, domain):
    """Run this program again inside a network namespace made here, with only lo up; the
    namespace and whatever still runs in it are removed on every way out. @return its status"""
    if os.geteuid() != 0:
        print("dock-conformance: --netns needs root (ip netns)", file=sys.stderr)
        return 2
    if shutil.which("ip") is None:
        print("dock-conformance: --netns needs ip (iproute2)", file=sys.stderr)
        return 2
    ns = "dock-kit-%d-%d" % (domain, os.getpid())
    reap_stale_netns()
    if subprocess.run(["ip", "netns", "add", ns]).returncode != 0:
        print("dock-conformance: cannot create the network namespace %s" % ns, file=sys.stderr)
        return 1
    try:
        if subprocess.run(["ip", "netns", "exec", ns, "ip", "link", "set", "lo", "up"]).returncode != 0:
            return 1
        env = dict(os.environ, DOCK_IN_NETNS=ns)
        return subprocess.run(["ip", "netns", "exec", ns, sys.executable, os.path.realpath(__file__)] + argv,
                              env=env).returncode
    finally:
        pids = subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True).stdout.split()
        for pid in pids:
            try:
                os.kill(int(pid), signal.SIGKILL)
            except (OSError, ValueError):
                pass
        subprocess.run(["ip", "netns", "del", ns])


def main(argv):
    if "--version" in argv:  # before the required options (help2man asks for it alone)
        print(version(HERE))
        return 0
    if "--contract" in argv:
        print(contract(HERE))
        return 0
    if "--matrix" in argv:
        return matrix(argv[argv.index("--matrix") + 1:])
    if "--help-params" in argv:  # what --set takes: dock-sim's parameter table
        return subprocess.run([os.path.join(HERE, "dock-sim"), "--help-params"]).returncode
    a = parse_args(argv)
    if a.netns and not os.environ.get("DOCK_IN_NETNS"):
        return in_netns(argv, a.domain)
    for tool in ("dock-launch", "dock-sim", "dock-doctor", "dock-echo", "dock-qos-table"):
        if not os.access(os.path.join(a.bin, tool), os.X_OK):
            print("dock-conformance: %s not found in %s (--bin)" % (tool, a.bin), file=sys.stderr)
            return 2
    if not os.access(a.candidate, os.X_OK):
        print("dock-conformance: --candidate %s: not an executable program" % a.candidate, file=sys.stderr)
        return 2
    if os.path.exists(a.junit):
        print("dock-conformance: --junit %s exists: never overwritten" % a.junit, file=sys.stderr)
        return 2
    work = a.work or tempfile.mkdtemp(prefix="dock-conformance.")
    if a.work:
        if os.path.exists(work) and os.listdir(work):
            print("dock-conformance: --work %s is not empty: never overwritten" % work, file=sys.stderr)
            return 2
        os.makedirs(work, exist_ok=True)
    ids, idl = component_ids(a.bin)
    role_id = ids[id_name(a.role)]
    outputs = role_outputs(a.bin, a.role)
    scenario = [x for s in a.set for x in ("--set", s)] or DEFAULT_SCENARIO
    extra = shlex.split(a.args)
    checks = []

    sim = subprocess.run([os.path.join(a.bin, "dock-sim")] + scenario + ["--out", os.path.join(work, "sim")],
                         capture_output=True, text=True)
    if sim.returncode != 0:
        print("dock-conformance: dock-sim refused the scenario: %s" % sim.stderr.strip(), file=sys.stderr)
        return 2
    main_dir = os.path.join(work, "main")
    os.makedirs(main_dir)
    capture, capture_error = start_capture(a, main_dir)
    wrapper = write_wrapper(main_dir + "-candidate", a.candidate, extra)
    launch, echo, doctor_rc = run_stack(a, main_dir, wrapper, scenario, True, role_id)
    launch_rc = finish(launch, echo)
    stop_capture(capture)
    run = os.path.join(main_dir, "run")

    checks.append(Check("discovery_and_qos").judge(check_discovery, doctor_rc, main_dir))
    c = Check("type_on_the_wire")
    if a.no_capture:
        c.skip("--no-capture")
    elif capture_error:
        c.fail("a capture of the run (tshark on lo)", capture_error)
    else:
        c.judge(check_wire, a, main_dir, role_id, idl)
    checks.append(c)
    checks.append(Check("lockstep_answers" if a.time == "lockstep" else "answers_in_order").judge(check_answers, a, run, os.path.join(work, "sim"), outputs))
    checks.append(Check("run_matches_reference").judge(check_reference, a, run, os.path.join(work, "sim")))
    checks.append(Check("health_states").judge(check_health, main_dir, role_id))
    checks.append(Check("liveliness_and_deadline").judge(check_liveliness, a, main_dir, run, role_id, outputs))
    c = Check("clean_end_on_dispose")
    rc = read_int(main_dir + "-candidate.rc")
    if rc != 0 or launch_rc != 0:
        c.fail("the candidate ends by itself with 0 after the run (and the stack with it)",
               "candidate exit %s, dock-launch exit %d" % (rc, launch_rc))
    checks.append(c)

    c = Check("exit_3_on_sigterm")
    if not wait_for(os.path.join(main_dir, "launch.err"), r"^dock-plant: RUNNING", 0):
        c.skip("the stack never ran with this candidate (see the other checks): no run to stop")
        checks.append(c)
        return report(a, checks, work, idl)
    sig_dir = os.path.join(work, "sigterm")
    os.makedirs(sig_dir)
    wrapper = write_wrapper(sig_dir + "-candidate", a.candidate, extra)
    launch, echo, _ = run_stack(a, sig_dir, wrapper, scenario, False, role_id)
    if wait_for(os.path.join(sig_dir, "launch.err"), r"^dock-plant: RUNNING", 20):
        time.sleep(0.3)
        pid = read_int(sig_dir + "-candidate.pid")
        if pid:
            os.kill(pid, signal.SIGTERM)
    finish(launch, echo)
    rc = read_int(sig_dir + "-candidate.rc")
    if rc != 3:
        c.fail("exit status 3 after SIGTERM during the run", "%s" % rc)
    checks.append(c)
    return report(a, checks, work, idl)


def report(a, checks, work, idl):
    write_junit(a, checks, work, idl)
    failed = [x for x in checks if x.failure]
    for x in checks:
        print("%-26s %s%s" % (x.name, "FAIL: " + x.failure if x.failure else "skipped: " + x.skipped if x.skipped else "ok",
                              "" if x.failure or not x.detail or "\n" in x.detail else " (%s)" % x.detail))
    print("dock-conformance: %s as %s (%s): %d checks, %d failed; runs in %s; report %s" %
          (a.candidate, a.role, a.time, len(checks), len(failed), work, a.junit))
    return 1 if failed else 0


def matrix(paths):
    """The vendor x role x mode table of the kit's JUnit reports, one row per report."""
    rows = []
    for path in paths:
        try:
            suite = ET.parse(path).getroot()
        except (OSError, ET.ParseError) as e:
            print("dock-conformance: --matrix %s: %s" % (path, e), file=sys.stderr)
            return 2
        props = {p.get("name"): p.get("value") for p in suite.iter("property")}
        cases = list(suite.iter("testcase"))
        failed = [c.get("name") for c in cases if c.find("failure") is not None]
        skipped = [c.get("name") for c in cases if c.find("skipped") is not None]
        mode = props.get("time", "?") + (", guided" if "approach=guided" in props.get("scenario", "") else "")
        result = "conforms" if not failed else "fails: " + ", ".join(failed)
        if skipped:
            result += " (not judged: %s)" % ", ".join(skipped)
        rows.append((props.get("vendor", "?"), props.get("role", "?"), mode,
                     "%d of %d" % (len(cases) - len(failed) - len(skipped), len(cases)), result))
    print("| vendor | role | mode | checks passed | result |")
    print("|---|---|---|---|---|")
    for r in sorted(rows):
        print("| %s |" % " | ".join(r))
    return 0


def write_junit(a, checks, work, idl):
    suite = ET.Element("testsuite", name="dock-conformance %s %s" % (a.role, a.time), tests=str(len(checks)),
                       failures=str(sum(1 for c in checks if c.failure)),
                       skipped=str(sum(1 for c in checks if c.skipped)))
    props = ET.SubElement(suite, "properties")
    vendor = next((c.vendor for c in checks if c.vendor), "not captured")
    scenario = " ".join("--set " + x for x in a.set)
    for k, v in (("candidate", os.path.realpath(a.candidate)), ("role", a.role), ("time", a.time),
                 ("vendor", vendor), ("scenario", scenario), ("work", work), ("idl", idl)):
        ET.SubElement(props, "property", name=k, value=v)
    for c in checks:
        tc = ET.SubElement(suite, "testcase", classname="%s.%s" % (a.role, a.time), name=c.name,
                           time="%.3f" % c.seconds)
        if c.failure:
            ET.SubElement(tc, "failure", message=c.failure).text = c.failure
        elif c.skipped:
            ET.SubElement(tc, "skipped", message=c.skipped)
        if c.detail:
            ET.SubElement(tc, "system-out").text = c.detail
    tmp = a.junit + ".tmp"
    ET.ElementTree(suite).write(tmp, encoding="utf-8", xml_declaration=True)
    os.rename(tmp, a.junit)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
