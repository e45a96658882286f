#!/usr/bin/env python3
"""dock-console's history (issue 13) against dock-recorder's recording.h5 of the same run.

live:      a lockstep run by dock-launch --console: once it is over, the whole range of the ring
           holds every LatchSensor sample of the run (the recorder's table, value for value, with
           the same source stamps), a time range gives exactly the rows stamped in it, max=N spreads
           N of them; bad requests get their 4xx and the console goes on serving.
recording: dock-console --recording DIR serves the same rows from the finished run's file.
usage: console_history.py live|recording BIN WORK DOMAIN PORT
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request

import h5py

mode, bin_dir, work, domain, port = sys.argv[1:6]
base = "http://127.0.0.1:%s" % port


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def get(path, method="GET", body=None):
    """(status, parsed JSON) of a request to the console."""
    req = urllib.request.Request(base + path, method=method, data=body)
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read() or b"{}")


def wait_serving(proc, out, seconds):
    end = time.time() + seconds
    while time.time() < end and proc.poll() is None:
        if os.path.exists(out) and "serving http://127.0.0.1:%s/" % port in open(out).read():
            return
        time.sleep(0.1)
    fail("the console did not serve within %g s (exit %s)" % (seconds, proc.poll()))


def recorded(run):
    with h5py.File(os.path.join(run, "recording.h5"), "r") as f:
        t = f["LatchSensor"]
        return list(t["src_ns"]), list(t["p"])


def check_history(run):
    src, p = recorded(run)
    st, rows = get("/api/history?key=LatchSensor.p")
    if st != 200 or len(rows) != len(p):
        fail("the whole range: %d rows (status %d), the recording has %d" % (len(rows), st, len(p)))
    for i, (r, ns, v) in enumerate(zip(rows, src, p)):
        if r["value"] != v or abs(r["utc"] - ns * 1e-6) > 1e-3:
            fail("row %d: %s, the recording has p = %r at %d ns" % (i, r, v, ns))
    a, b = src[len(src) // 4] // 10**6, src[len(src) // 2] // 10**6  # [ms], whole: exact bounds
    st, rows = get("/api/history?key=LatchSensor.p&start=%d&end=%d" % (a, b))
    want = [v for ns, v in zip(src, p) if a * 10**6 <= ns <= b * 10**6]
    if st != 200 or [r["value"] for r in rows] != want:
        fail("range [%d, %d] ms: %d rows, the recording has %d" % (a, b, len(rows), len(want)))
    st, rows = get("/api/history?key=LatchSensor.p&max=100")
    if st != 200 or len(rows) != 100 or rows[-1]["value"] != p[-1]:
        fail("max=100: %d rows, the last %s (the newest is %r)" % (len(rows), rows[-1:], p[-1]))
    print("ok: %s history: %d rows of LatchSensor.p equal to recording.h5's, a range gives its %d rows, max=100 spreads 100"
          % (mode, len(p), len(want)))


def check_bad_requests():
    bad = [("/api/history?key=LatchSensor.nope", "GET", None, 404), ("/api/history", "GET", None, 400),
           ("/api/history?key=LatchSensor.p&start=abc", "GET", None, 400),
           ("/api/history?key=LatchSensor.p&start=5&end=1", "GET", None, 400),
           ("/api/history?key=LatchSensor.p&max=0", "GET", None, 400),
           ("/" + "a" * 600, "GET", None, 414), ("/api/status", "POST", b"x=1", 405),
           ("/api/status", "GET", b"x" * 100, 413), ("/api/nothing", "GET", None, 404),
           ("/.hidden", "GET", None, 400), ("/index.html?x=" + "b" * 40000, "GET", None, None)]
    for path, method, body, want in bad:
        try:
            st, _ = get(path, method, body)
        except Exception as e:  # an oversized request may be cut off: the console must still serve
            st = "closed (%s)" % type(e).__name__
        if want is not None and st != want:
            fail("%s %s: status %s, expected %d" % (method, path[:60], st, want))
        if want is None and not (isinstance(st, str) or 400 <= st < 500):
            fail("%s %s...: status %s, expected a 4xx" % (method, path[:40], st))
    st, _ = get("/api/status")
    if st != 200:
        fail("after the bad requests the console answers %d" % st)
    print("ok: %d bad requests refused with their 4xx, the console still serving" % len(bad))


def live():
    out = os.path.join(work, "launch.out")
    run = os.path.join(work, "run")
    shutil.rmtree(run, ignore_errors=True)  # dock-launch never overwrites a run's folder
    launch = subprocess.Popen([os.path.join(bin_dir, "dock-launch"), "--out", run, "--domain", domain, "--no-plot",
                               "--console-listen", "127.0.0.1:" + port, "--console-linger", "60"],
                              stdout=open(out, "w"), stderr=open(os.path.join(work, "launch.err"), "w"))
    try:
        wait_serving(launch, out, 20)
        end = time.time() + 60
        while time.time() < end:  # the run is over when the recorder's file is in place
            st, rows = get("/api/history?key=LatchStatus.run_complete&strategy=latest")
            if rows and rows[0]["value"] == 1 and os.path.exists(os.path.join(run, "recording.h5")):
                break
            time.sleep(0.5)
        else:
            fail("the run did not complete within 60 s")
        check_history(run)
        check_bad_requests()
    finally:
        launch.send_signal(signal.SIGTERM)
        launch.wait(timeout=30)


def recording():
    run = os.path.join(work, "run")
    shutil.rmtree(run, ignore_errors=True)  # a run of its own, fresh
    subprocess.run([os.path.join(bin_dir, "dock-launch"), "--out", run, "--domain", domain, "--no-plot"],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120, check=True)
    out = os.path.join(work, "console.out")
    console = subprocess.Popen([os.path.join(bin_dir, "dock-console"), "--recording", run, "--listen", "127.0.0.1:" + port],
                               stdout=open(out, "w"), stderr=subprocess.STDOUT)
    try:
        wait_serving(console, out, 20)
        st, status = get("/api/status")
        if not status["source"].startswith("recording "):
            fail("the console says its source is %s" % status["source"])
        check_history(run)
    finally:
        console.send_signal(signal.SIGTERM)
        console.wait(timeout=30)


os.makedirs(work, exist_ok=True)
live() if mode == "live" else recording()
