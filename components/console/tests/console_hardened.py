#!/usr/bin/env python3
"""dock-console against web attackers (issue 28, item 6), with raw sockets to 127.0.0.1 only.

host:    a foreign Host (a DNS-rebinding name, a wrong port, none at all) gets 421 on the page, the
         API and the stream; 127.0.0.1:PORT, localhost:PORT and [::1]:PORT are served.
headers: every answer (the page, a file, JSON, a refusal, the stream) has X-Content-Type-Options
         nosniff, a Content-Security-Policy with frame-ancestors 'none', X-Frame-Options DENY.
held:    64 idle connections held, then 64 more sending their headers a byte every 0.5 s, then 20
         live streams never read: after each, a new client's GET /api/status is answered within
         2 s; the console counts the connections it displaced and the streams it ended.
timeout: one connection trickling its headers is closed by the console 5 s after it connected
         (CONSOLE_REQUEST_TIMEOUT_NS), while a live stream read for 7 s goes on.
Every check runs; the failures are listed at the end. At most 170 sockets, about 30 s.
usage: console_hardened.py BIN WORK DOMAIN PORT
"""
import json
import os
import select
import shutil
import socket
import struct
import subprocess
import sys
import time

bin_dir, work, domain, port = sys.argv[1:5]
port = int(port)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def connect():
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))  # close: RST, no TIME_WAIT
    return s


def request(path, host="127.0.0.1:%d" % port, version="1.1", head_only=False, timeout=5.0):
    """(status, {header: value}, body) of one request on a new connection; (None, {}, why) on no answer."""
    try:
        s = connect()
        s.settimeout(timeout)
        lines = ["GET %s HTTP/%s" % (path, version)] + (["Host: " + host] if host is not None else [])
        s.sendall(("\r\n".join(lines + ["Connection: close", "", ""])).encode())
        data = b""
        while b"\r\n\r\n" not in data or not head_only:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
        s.close()
    except OSError as e:
        return None, {}, str(e)
    head, _, body = data.partition(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    if not lines[0].startswith("HTTP/"):
        return None, {}, "no answer (%d bytes)" % len(data)
    hdrs = {k.strip().lower(): v.strip() for k, _, v in (l.partition(":") for l in lines[1:])}
    return int(lines[0].split()[1]), hdrs, body


def status():
    st, _, body = request("/api/status")
    return json.loads(body)["connections"] if st == 200 else {}


def new_client_served(what):
    t0 = time.monotonic()
    st, _, body = request("/api/status", timeout=2.0)
    dt = time.monotonic() - t0
    check(st == 200, "%s: a new client's GET /api/status answered %s in %.3f s (limit 2 s)" % (what, st, dt))
    return dt


def check_hosts():
    for host in ["evil.example:%d" % port, "evil.example", "127.0.0.1.evil.example:%d" % port, "localhost:1",
                 "127.0.0.1"]:
        for path in ["/", "/api/dictionary", "/api/events"]:
            st, _, _ = request(path, host=host, head_only=True)
            check(st == 421, "Host %s, GET %s: %s (421 expected)" % (host, path, st))
    st, _, _ = request("/api/status", host=None, version="1.0")
    check(st == 421, "HTTP/1.0 without a Host: %s (421 expected)" % st)
    for host in ["127.0.0.1:%d" % port, "localhost:%d" % port, "[::1]:%d" % port]:
        st, _, _ = request("/api/status", host=host)
        check(st == 200, "Host %s served: %s" % (host, st))


def check_headers():
    for path, host in [("/", None), ("/dock-plugin.js", None), ("/api/status", None), ("/api/nope", None),
                       ("/api/events", None), ("/api/status", "evil.example:%d" % port)]:
        st, h, _ = request(path, host=host or "127.0.0.1:%d" % port, head_only=True)
        csp = h.get("content-security-policy", "")
        ok = (h.get("x-content-type-options") == "nosniff" and "frame-ancestors 'none'" in csp and
              "script-src 'self' 'unsafe-eval';" in csp and h.get("x-frame-options") == "DENY")
        check(ok, "GET %s (Host %s, %s): nosniff, CSP with frame-ancestors 'none', X-Frame-Options DENY: %s" %
              (path, host or "ours", st, {k: h.get(k) for k in ("x-content-type-options", "x-frame-options")}))


def held_phase():
    held = []
    for _ in range(64):  # idle: connected, nothing sent
        held.append(connect())
    new_client_served("64 idle connections held")
    slow = []
    for _ in range(64):  # slow headers: the request line, then a byte of a header every 0.5 s
        s = connect()
        s.sendall(("GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nX-Slow: " % port).encode())
        slow.append(s)
    for _ in range(2):
        time.sleep(0.5)
        for s in slow:
            try:
                s.send(b"a")
            except OSError:
                pass
    new_client_served("64 slow-header connections held (and the idle ones)")
    streams = []
    for _ in range(20):  # live streams never read
        s = connect()
        s.sendall(("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n" % port).encode())
        streams.append(s)
    time.sleep(0.5)
    new_client_served("20 live streams held unread (and the rest)")
    c = status()
    print("console's counts: %s" % c)
    check(c.get("displaced", 0) >= 64, "the console displaced %s held connections (at least 64 expected)" % c.get("displaced"))
    check(c.get("streams_displaced", 0) >= 4, "the console ended %s streams beyond 16 (at least 4 expected)" %
          c.get("streams_displaced"))
    for s in held + slow + streams:
        s.close()


def timeout_phase():
    time.sleep(1.0)
    stream = connect()
    stream.sendall(("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n" % port).encode())
    s = connect()
    t0 = time.monotonic()
    s.sendall(b"GET / HTTP/1.1\r\nX-Slow: ")
    closed_at = None
    stream_bytes_late = 0
    while time.monotonic() - t0 < 7.0:
        r, _, _ = select.select([s, stream], [], [], 0.5)
        if stream in r:
            got = stream.recv(65536)
            if time.monotonic() - t0 > 6.0:
                stream_bytes_late += len(got)
        if s in r and closed_at is None:
            try:
                data = s.recv(4096)
            except OSError:
                data = b""
            if not data:
                closed_at = time.monotonic() - t0
        if closed_at is None:
            try:
                s.send(b"a")
            except OSError:
                closed_at = time.monotonic() - t0
    check(closed_at is not None and 4.5 <= closed_at <= 6.5,
          "a connection trickling its headers closed by the console after %s s (5 s expected)" %
          (None if closed_at is None else "%.2f" % closed_at))
    check(stream_bytes_late > 0, "a live stream still sends after 6 s (%d bytes in its 7th second)" % stream_bytes_late)
    s.close()
    stream.close()


def main():
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out, err = open(os.path.join(work, "console.out"), "w"), open(os.path.join(work, "console.err"), "w")
    proc = subprocess.Popen([os.path.join(bin_dir, "dock-console"), "--domain", domain, "--listen",
                             "127.0.0.1:%d" % port], stdout=out, stderr=err)
    try:
        end = time.time() + 20
        while time.time() < end and "serving http" not in open(os.path.join(work, "console.out")).read():
            time.sleep(0.1)
        check_hosts()
        check_headers()
        held_phase()
        timeout_phase()
        check(proc.poll() is None, "the console still runs")
    finally:
        proc.terminate()
        proc.wait(10)
    if failures:
        print("FAIL: %d checks failed (above); the console's stderr:" % len(failures))
        print(open(os.path.join(work, "console.err")).read()[-3000:])
        sys.exit(1)
    print("ok: every check passed")


main()
