#!/usr/bin/env python3
"""Run one installed systemd unit's command as systemd 252 would run it, for the deployment tests
on machines without systemd as PID 1 (containers, CI): the settings are read from the unit file
itself, so a test that uses this runner fails when a unit's setting does not do what the docs say.

Emulated (systemd.service(5), systemd.unit(5)):
  Type=notify        the unit is started at READY=1 (on its own NOTIFY_SOCKET); TimeoutStartSec=
                     bounds the wait (then SIGTERM, a failure)
  WatchdogSec=       WATCHDOG_USEC given to the process; armed at READY=1, reset by each WATCHDOG=1,
                     disarmed by STOPPING=1 (the unit is deactivating: systemd watches only a
                     running one); when it runs out: SIGABRT (WatchdogSignal=), a failure ("watchdog")
  Restart=           no | on-failure | always; RestartSec= before the next start;
                     RestartPreventExitStatus= and SuccessExitStatus= (exit statuses only)
  StartLimitIntervalSec=, StartLimitBurst=  (systemd's defaults 10 s and 5): a start beyond the
                     burst within the interval is refused and the unit stays failed
  TimeoutStopSec=    after STOPPING=1 or SIGTERM (the test's stop), then SIGKILL, a failure
The runner stops after --for seconds (then SIGTERM to the process), or when the unit has ended
for good (no restart due). Every event is a JSON line in EVENTS, with its CLOCK_MONOTONIC time:
  start (pid), ready, watchdog (the kill), stop (the runner's bound reached: SIGTERM), exit
  (status or signal, failed or not), restart_limit, done. The process's output goes to LOG (appended at each start, as a journal keeps it).
Usage: unit_runner.py UNIT_FILE LOG EVENTS --for SECONDS -- CMD..."""
import json
import os
import signal
import socket
import subprocess
import sys
import time


def seconds(text, default):
    """A systemd time span (systemd.time(7)): '200ms', '1s', '5', '1min', 'infinity'."""
    if text is None:
        return default
    text = text.strip()
    if text == "infinity":
        return float("inf")
    total, num, unit = 0.0, "", ""
    scale = {"": 1, "s": 1, "sec": 1, "ms": 1e-3, "us": 1e-6, "min": 60, "m": 60, "h": 3600}
    for ch in text + " ":
        if ch.isdigit() or ch == ".":
            if unit:
                total += float(num) * scale[unit]
                num, unit = "", ""
            num += ch
        elif ch.isalpha():
            unit += ch
        elif num:
            total += float(num) * scale[unit]
            num, unit = "", ""
    return total


def read_unit(path):
    """The unit's settings: the last assignment of each key wins; an empty one resets a list."""
    keys = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line[0] in "#;[" or "=" not in line:
                continue
            k, v = line.split("=", 1)
            keys.setdefault(k.strip(), []).append(v.strip())
    return keys


def last(keys, k):
    return keys[k][-1] if k in keys else None


def statuses(keys, k):
    out = set()
    for v in keys.get(k, []):
        if v == "":
            out = set()
        out |= {int(w) for w in v.split() if w.isdigit()}
    return out


class Unit:
    def __init__(self, path, log, events, cmd):
        keys = read_unit(path)
        self.cmd, self.log_path = cmd, log
        self.events = open(events, "a")
        self.notify = last(keys, "Type") == "notify"
        self.watchdog_s = seconds(last(keys, "WatchdogSec"), 0)
        self.restart = last(keys, "Restart") or "no"
        self.restart_s = seconds(last(keys, "RestartSec"), 0.1)
        self.prevent = statuses(keys, "RestartPreventExitStatus")
        self.success = statuses(keys, "SuccessExitStatus") | {0}
        self.limit_s = seconds(last(keys, "StartLimitIntervalSec"), 10)
        self.burst = int(last(keys, "StartLimitBurst") or 5)
        self.start_timeout_s = seconds(last(keys, "TimeoutStartSec"), 90)
        self.stop_timeout_s = seconds(last(keys, "TimeoutStopSec"), 90)
        self.starts = []
        self.sock_path = events + ".notify"

    def event(self, kind, **kw):
        kw.update(t=time.monotonic(), event=kind)
        self.events.write(json.dumps(kw) + "\n")
        self.events.flush()

    def spawn(self):
        if os.path.exists(self.sock_path):
            os.unlink(self.sock_path)
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.sock.bind(self.sock_path)
        self.sock.setblocking(False)
        env = dict(os.environ)
        env.pop("WATCHDOG_PID", None)
        env.pop("WATCHDOG_USEC", None)
        if self.notify:
            env["NOTIFY_SOCKET"] = self.sock_path
        if self.watchdog_s > 0:
            env["WATCHDOG_USEC"] = str(int(self.watchdog_s * 1e6))
        with open(self.log_path, "a") as log:
            self.proc = subprocess.Popen(self.cmd, env=env, stdout=log, stderr=subprocess.STDOUT)
        self.starts.append(time.monotonic())
        self.ready_at = None if self.notify else time.monotonic()
        self.fed_at = self.ready_at
        self.stopping_at = None
        self.killed_for = None
        self.event("start", pid=self.proc.pid, n=len(self.starts))

    def read_notify(self, now):
        while True:
            try:
                msg = self.sock.recv(4096).decode(errors="replace").split("\n")
            except BlockingIOError:
                return
            if "READY=1" in msg and self.ready_at is None:
                self.ready_at = self.fed_at = now
                self.event("ready")
            if "WATCHDOG=1" in msg:
                self.fed_at = now
            if "STOPPING=1" in msg and self.stopping_at is None:
                self.stopping_at = now

    def supervise(self, now):
        """While the process runs: the start timeout and the watchdog, as systemd judges them."""
        if self.killed_for:
            return
        if self.stopping_at is not None:
            if now - self.stopping_at > self.stop_timeout_s:
                self.killed_for = "stop-timeout"
                self.proc.send_signal(signal.SIGKILL)
                self.event("stop_timeout")
        elif self.ready_at is None and now - self.starts[-1] > self.start_timeout_s:
            self.killed_for = "start-timeout"
            self.proc.send_signal(signal.SIGTERM)
            self.event("start_timeout")
        elif self.ready_at is not None and self.watchdog_s > 0 and now - self.fed_at > self.watchdog_s:
            self.killed_for = "watchdog"
            self.proc.send_signal(signal.SIGABRT)
            self.event("watchdog", silent_s=now - self.fed_at)

    def ended(self, rc):
        """The process ended with rc: is a restart due?"""
        failed = self.killed_for is not None or rc not in self.success
        self.event("exit", status=rc, failed=failed, reason=self.killed_for or ("exit-code" if failed else "success"))
        self.sock.close()
        due = self.restart == "always" or (self.restart == "on-failure" and failed)
        return due and rc not in self.prevent  # RestartPreventExitStatus= holds for any Restart=

    def limit_hit(self, now):
        recent = [t for t in self.starts if now - t < self.limit_s]
        return len(recent) >= self.burst


def run(unit, for_s):
    t_end = time.monotonic() + for_s
    stopping = False

    def stop(signum, frame):
        nonlocal stopping
        stopping = True

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    unit.spawn()
    restart_at = None
    while True:
        now = time.monotonic()
        if restart_at is None:
            unit.read_notify(now)
            rc = unit.proc.poll()
            if rc is not None:
                if stopping or not unit.ended(rc):
                    break
                restart_at = now + unit.restart_s
            elif stopping or now > t_end:
                unit.event("stop")  # the runner's bound (or the test's stop), not the unit's doing
                unit.proc.send_signal(signal.SIGTERM)
                try:
                    unit.proc.wait(timeout=min(unit.stop_timeout_s, 10))
                except subprocess.TimeoutExpired:
                    unit.proc.kill()
                unit.ended(unit.proc.wait())
                break
            else:
                unit.supervise(now)
        elif stopping or now > t_end:
            break
        elif now >= restart_at:
            restart_at = None
            if unit.limit_hit(now):
                unit.event("restart_limit", starts=len(unit.starts))
                break
            unit.spawn()
        time.sleep(0.005)
    unit.event("done", starts=len(unit.starts))


def main(argv):
    if len(argv) < 7 or argv[4] != "--for" or argv[6] != "--":
        print(__doc__, file=sys.stderr)
        return 2
    run(Unit(argv[1], argv[2], argv[3], argv[7:]), float(argv[5]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
