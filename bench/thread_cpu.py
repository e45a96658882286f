#!/usr/bin/python3
"""CPU time and context switches per process role and per thread kind, from /proc (issue 21, item 1).

  thread_cpu.py poll ROOT_PID OUT [INTERVAL]
      Polls ROOT_PID and its descendants until ROOT_PID is gone, every INTERVAL seconds (0.1).
      For every thread: CPU time from /proc/PID/task/TID/schedstat [ns] and the voluntary and
      involuntary context switches from .../status, the last value seen kept (a thread that ends
      loses at most one interval: that loss is the same in a long and a short run, so it cancels
      when two runs are differenced). Writes OUT (TSV, whole or not at all: OUT.tmp then rename):
      role pid tid comm kind cpu_ns vcs ics
  thread_cpu.py diff LONG SHORT STEPS PREFIX
      LONG minus SHORT, per role and thread kind, divided by STEPS (the steps the long run did more):
      prints a Markdown table on stdout and "PREFIX_ROLE_KIND_cpu value", "PREFIX_ROLE_{cpu,vcs,ics} value"
      lines (ROLE "all": every role) on stderr, for the bench's results file.
  thread_cpu.py share OUT SECONDS PREFIX
      Per role: its CPU over SECONDS of wall time as % of one core ("PREFIX_ROLE_pct value").

The role is the program's name (argv[0]'s basename; ddsperf-ping, ddsperf-pong); /usr/bin/time, timeout and the shells are
left out. Thread kinds: recv (Cyclone's recvUC / recv / recvMC: the receive threads), tev (timed
events: heartbeats, acks, lease), dq (delivery queues dq.*), own (the process's main thread, and in
a composed process the threads that carry the process's own name: dock-launch/COMPONENT, the
components, in the order tools/dock_compose.c makes them), other (named: gc).
Exit status: 0; 2 bad arguments; 3 a file missing or unreadable.
"""
import os
import sys
import time

SKIP = {"time", "timeout", "sh", "bash", "dash", "nsenter", "env", "sleep"}
OWN = {"ping", "pong"}  # ddsperf names its own thread by its mode
KINDS = ("recv", "tev", "dq", "own", "other")


def kind_of(comm, pcomm, pid, tid):
    if comm.startswith("recv"):
        return "recv"
    if comm == "tev":
        return "tev"
    if comm.startswith("dq."):
        return "dq"
    if tid == pid or comm == pcomm or comm in OWN:
        return "own"
    return "other"


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return None


def children_of(root):
    """ROOT and every descendant, from one scan of /proc."""
    parent = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            s = read("/proc/%s/stat" % d)
            if s:
                parent[int(d)] = int(s[s.rindex(")") + 2:].split()[1])
    out, todo = [], [root]
    while todo:
        p = todo.pop()
        out.append(p)
        todo.extend(c for c, pp in parent.items() if pp == p)
    return out


def role_of(pid):
    cmd = read("/proc/%d/cmdline" % pid)
    if not cmd:
        return None
    argv = cmd.split("\0")
    base = os.path.basename(argv[0])
    if base == "ddsperf":  # ping and pong are one program: the role is the mode
        base += "-" + next((a for a in argv if a in ("ping", "pong")), "other")
    return base


def sample(pids, seen):
    for pid in pids:
        role = role_of(pid)
        pcomm = (read("/proc/%d/comm" % pid) or "").strip()
        if role is None or role in SKIP:
            continue
        try:
            tids = os.listdir("/proc/%d/task" % pid)
        except OSError:
            continue
        for t in tids:
            base = "/proc/%d/task/%s/" % (pid, t)
            ss, st, comm = read(base + "schedstat"), read(base + "status"), read(base + "comm")
            if not ss or not st or comm is None:
                continue
            f = {k: v for k, _, v in (ln.partition(":") for ln in st.splitlines())}
            comm = comm.strip()
            seen[(pid, int(t))] = (role, comm, kind_of(comm, pcomm, pid, int(t)), int(ss.split()[0]),
                                   int(f["voluntary_ctxt_switches"]), int(f["nonvoluntary_ctxt_switches"]))


COMPOSED = ("signals", "dock-gnc", "dock-impedance", "dock-latch-monitor", "dock-plant", "dock-recorder")


def name_composed(seen):
    """dock-launch --composed: its unnamed threads are, in the order they are made (tools/dock_compose.c),
    the signal thread and the components; each gets the role dock-launch/COMPONENT. Cyclone's threads,
    one set for the process, keep the role dock-launch. Any other count of unnamed threads: no roles."""
    for pid in {p for (p, _), v in seen.items() if v[0] == "dock-launch"}:
        tids = sorted(t for (p, t), v in seen.items() if p == pid and t != pid and v[1] == "dock-launch")
        if len(tids) != len(COMPOSED):
            continue
        for t, name in zip(tids, COMPOSED):
            v = seen[(pid, t)]
            seen[(pid, t)] = ("dock-launch/" + name,) + v[1:]


def poll(root, out, interval):
    seen, pids, last_scan = {}, [], 0.0
    while os.path.exists("/proc/%d" % root):
        now = time.monotonic()
        if now - last_scan > 0.5:  # the processes start once; a scan of /proc costs more than a sample
            pids, last_scan = children_of(root), now
        sample(pids, seen)
        time.sleep(interval)
    name_composed(seen)
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        for (pid, tid), (role, comm, kind, ns, vcs, ics) in sorted(seen.items()):
            f.write("%s\t%d\t%d\t%s\t%s\t%d\t%d\t%d\n" % (role, pid, tid, comm, kind, ns, vcs, ics))
    os.rename(tmp, out)


def load(path):
    """{(role, kind): [cpu_ns, vcs, ics, threads]} and the 'other' threads' names."""
    agg, names = {}, set()
    with open(path) as f:
        for ln in f:
            role, _, _, comm, kind, ns, vcs, ics = ln.rstrip("\n").split("\t")
            a = agg.setdefault((role, kind), [0, 0, 0, 0])
            a[0] += int(ns); a[1] += int(vcs); a[2] += int(ics); a[3] += 1
            if kind == "other":
                names.add(comm)
    return agg, names


def z(x, res=0.005):
    return 0.0 if abs(x) < res else x


def diff(long_path, short_path, steps, prefix):
    la, names = load(long_path)
    sa, _ = load(short_path)
    per = {}  # (role, kind): [CPU us, voluntary, involuntary] per step
    for key, l in la.items():
        s = sa.get(key, [0, 0, 0, 0])
        # a difference below the print resolution is 0 (no "-0.00")
        per[key] = [z((l[0] - s[0]) / 1e3 / steps, 0.05), z((l[1] - s[1]) / steps), z((l[2] - s[2]) / steps), l[3]]
    for (role, kind), v in list(per.items()):
        a = per.setdefault(("all", kind), [0.0, 0.0, 0.0, 0])
        for i in range(4):
            a[i] += v[i]
    print("| %s: role | thread kind | threads | CPU per step [us] | voluntary switches per step | involuntary per step |" % prefix)
    print("|---|---|---|---|---|---|")
    for role in sorted({r for r, _ in per if r != "all"}) + ["all"]:
        rsum = [0.0, 0.0, 0.0]
        for kind in KINDS:
            if (role, kind) not in per:
                continue
            d = per[(role, kind)]
            for i in range(3):
                rsum[i] += d[i]
            print("| %s | %s | %d | %.1f | %.2f | %.2f |" % (role, kind, d[3], d[0], d[1], d[2]))
            print("%s_%s_%s_cpu %.1f" % (prefix, role, kind, d[0]), file=sys.stderr)
        print("| **%s** | all | | **%.1f** | %.2f | %.2f |" % (role, rsum[0], rsum[1], rsum[2]))
        for i, k in enumerate(("cpu", "vcs", "ics")):
            print("%s_%s_%s %.2f" % (prefix, role, k, rsum[i]), file=sys.stderr)
    if names:
        print("(other threads: %s)" % ", ".join(sorted(names)))


def share(path, seconds, prefix):
    agg, _ = load(path)
    for role in sorted({r for r, _ in agg}):
        ns = sum(v[0] for (r, _), v in agg.items() if r == role)
        print("%s_%s_pct %.1f" % (prefix, role, 100.0 * ns / 1e9 / seconds))


def main(argv):
    try:
        if len(argv) in (3, 4) and argv[0] == "poll":
            poll(int(argv[1]), argv[2], float(argv[3]) if len(argv) == 4 else 0.1)
        elif len(argv) == 5 and argv[0] == "diff":
            steps = float(argv[3])
            if steps <= 0:
                print("thread_cpu.py: diff: STEPS must be > 0, got %s" % argv[3])
                return 2
            diff(argv[1], argv[2], steps, argv[4])
        elif len(argv) == 4 and argv[0] == "share":
            share(argv[1], float(argv[2]), argv[3])
        else:
            print(__doc__.split("\n\n")[1])
            return 2
    except ValueError as e:
        print("thread_cpu.py: bad argument: %s" % e)
        return 2
    except OSError as e:
        print("thread_cpu.py: %s" % e)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
