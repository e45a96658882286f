#!/usr/bin/env python3
"""Every node tells systemd what a Type=notify unit with WatchdogSec= needs (dds/dock_sd.c),
judged from outside: the datagrams that arrive on the socket each node is given as NOTIFY_SOCKET
(as systemd gives one), with WATCHDOG_USEC set (as WatchdogSec= sets it). The five nodes run a
lockstep case F, each with its own socket and log, started the way dock-launch starts them, but
the plant first and alone: the others only once its READY=1 has come (within 20 s).
Asserted for each node, in the order of arrival:
  - READY=1 (with a STATUS=) comes once: for the plant before any peer exists (a unit is started
    once its node is on the domain; the wait for peers on hosts that boot later is the node's);
  - then a STATUS= naming RUNNING, only after the node's log says RUNNING;
  - WATCHDOG=1 comes repeatedly (at least 3), and no gap between READY, the WATCHDOGs and
    STOPPING is longer than WATCHDOG_USEC/2, the start-up wait included (the plant's, alone, too);
  - STOPPING=1 comes last, and the node exits 0.
Usage: sd_notify.py BIN_DIR WORK DOMAIN"""
import os
import shutil
import socket
import subprocess
import sys
import time

BIN, WORK, DOMAIN = sys.argv[1], sys.argv[2], sys.argv[3]
NODES = ["dock-gnc", "dock-impedance", "dock-latch-monitor", "dock-recorder", "dock-plant"]
# 1 s, the units' WatchdogSec= (the plant's is longer): pings every 250 ms (a quarter); a gap may
# reach 500 ms, twice the ping interval, before this fails. The start-up wait is watched too (a
# recorder setting up its files on a loaded machine went 327 ms without one), so the bound that
# was 200 ms with 400 ms is the units' own now.
WATCHDOG_USEC = 1000000
HALF_S = WATCHDOG_USEC / 2 / 1e6


def fail(msg):
    print("FAIL: " + msg)
    for name in NODES:
        log = os.path.join(WORK, name + ".log")
        if os.path.exists(log):
            print("---- " + name)
            print("".join(open(log).readlines()[-8:]), end="")
    sys.exit(1)


os.makedirs(WORK, exist_ok=True)
shutil.rmtree(os.path.join(WORK, "run"), ignore_errors=True)  # the recorder never overwrites a finished run
socks, procs = {}, {}
for name in NODES:
    path = os.path.join(WORK, name + ".notify")
    if os.path.exists(path):
        os.unlink(path)
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    s.bind(path)
    s.setblocking(False)
    socks[name] = (s, path)

events = {name: [] for name in NODES}  # (arrival time, message, log had RUNNING at arrival)
# CYCLONEDDS_URI empty (the test's environment): each node uses its built-in loopback-only config
common = ["--domain", DOMAIN, "--time", "lockstep", "--set", "T=6", "--startup-timeout", "60"]


def launch(name):
    env = dict(os.environ, NOTIFY_SOCKET=socks[name][1], WATCHDOG_USEC=str(WATCHDOG_USEC), CYCLONEDDS_URI="")
    env.pop("WATCHDOG_PID", None)
    extra = ["--out", os.path.join(WORK, "run")] if name == "dock-recorder" else []
    with open(os.path.join(WORK, name + ".log"), "w") as log:
        procs[name] = subprocess.Popen([os.path.join(BIN, name)] + common + extra, env=env, stderr=log,
                                       stdout=subprocess.DEVNULL)


def log_says_running(name):
    with open(os.path.join(WORK, name + ".log")) as f:
        return any((name + ": RUNNING") in line for line in f)


def receive():
    for name, (s, _) in socks.items():
        while True:
            try:
                data = s.recv(4096)
            except BlockingIOError:
                break
            msg = data.decode()
            running = log_says_running(name) if "RUNNING" in msg else None
            events[name].append((time.monotonic(), msg, running))


deadline = time.monotonic() + 120
launch("dock-plant")
try:
    t_ready = time.monotonic() + 20
    while not any(m.startswith("READY=1") for _, m, _ in events["dock-plant"]) and time.monotonic() < t_ready:
        receive()
        time.sleep(0.002)
    if not any(m.startswith("READY=1") for _, m, _ in events["dock-plant"]):
        fail("dock-plant alone sent no READY=1 within 20 s: a unit of it would not be started before its peers")
    alone = 1.0 if not os.environ.get("DOCK_SANITIZED") else 2.0  # [s] waiting alone, under its watchdog
    t_alone = time.monotonic() + alone
    while time.monotonic() < t_alone:
        receive()
        time.sleep(0.002)
    for name in NODES[:-1]:
        launch(name)
    while any(p.poll() is None for p in procs.values()) and time.monotonic() < deadline:
        receive()
        time.sleep(0.002)
finally:
    for p in procs.values():
        if p.poll() is None:
            p.kill()
for name, (s, _) in socks.items():  # what came after the last poll
    while True:
        try:
            events[name].append((time.monotonic(), s.recv(4096).decode(), None))
        except BlockingIOError:
            break

for name in NODES:
    rc = procs[name].wait()
    if rc != 0:
        fail("%s exited %d" % (name, rc))
    ev = events[name]
    kinds = [m.split("\n")[0] for _, m, _ in ev]
    ready = [i for i, k in enumerate(kinds) if k == "READY=1"]
    if len(ready) != 1:
        fail("%s: %d READY=1 messages, expected 1 (got %s)" % (name, len(ready), kinds[:5]))
    r = ready[0]
    if "STATUS=" not in ev[r][1]:
        fail("%s: READY=1 without a STATUS=" % name)
    if "WATCHDOG=1" in kinds[:r]:
        fail("%s: WATCHDOG=1 before READY=1" % name)
    if kinds[-1] != "STOPPING=1":
        fail("%s: the last message is %r, not STOPPING=1" % (name, kinds[-1]))
    status = [i for i, k in enumerate(kinds) if k.startswith("STATUS=") and "RUNNING" in k]
    if len(status) != 1 or status[0] < r:
        fail("%s: %d STATUS= naming RUNNING after READY=1, expected 1 (got %s)" % (name, len(status), kinds[:8]))
    if not ev[status[0]][2]:
        fail("%s: STATUS=RUNNING arrived before its log said RUNNING" % name)
    between = [e for i, e in enumerate(ev) if i >= r and i != status[0]]
    others = [k for i, k in enumerate(kinds[r + 1:-1], r + 1) if i != status[0] and k != "WATCHDOG=1"]
    if others:
        fail("%s: unexpected messages between READY and STOPPING: %s" % (name, sorted(set(others))))
    n_wd = len(between) - 2
    if n_wd < 3:
        fail("%s: %d WATCHDOG=1 between READY=1 and STOPPING=1, expected at least 3" % (name, n_wd))
    gaps = [b[0] - a[0] for a, b in zip(between, between[1:])]
    worst = max(gaps)
    if worst > HALF_S:
        i = gaps.index(worst)
        fail("%s: a gap of %.0f ms between notifications (%r and %r, %.2f s after READY), more than WATCHDOG_USEC/2 = "
             "%.0f ms" % (name, worst * 1e3, between[i][1], between[i + 1][1], between[i][0] - between[0][0],
                          HALF_S * 1e3))
    print("%-18s READY, STATUS=RUNNING after its log's RUNNING, %3d WATCHDOG over %.2f s (largest gap %.0f ms <= %.0f ms), STOPPING last"
          % (name, n_wd, between[-1][0] - between[0][0], worst * 1e3, HALF_S * 1e3))
print("ok: every node notified READY (the plant before any peer existed), RUNNING, WATCHDOG and STOPPING as a "
      "Type=notify unit with a watchdog")
