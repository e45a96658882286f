#!/usr/bin/env python3
"""The framework (dds/) knows no component (issue 22): it includes only its own headers, common/'s,
the IDL's and the system's; its CMake targets link only the IDL, common/, its own core and the
middleware's libraries; no include circle among its modules (x.c and x.h are one module); no file
over 600 lines. And the executor's state is its own: no file outside dds/ includes its private
headers (PRIVATE), a node asks the executor through dock_exec.h. Prints each breach on one line;
exit 1 if any.
Usage: check_framework.py SOURCE_DIR"""
import os
import re
import sys

ALLOWED_LINKS = {"dock_exec_core", "dock_health_ledger", "dock_idl", "dock_common", "CycloneDDS::ddsc", "Threads::Threads",
                 "OpenSSL::Crypto", "PkgConfig::SYSTEMD", "PkgConfig::CUNIT", "PUBLIC", "PRIVATE", "INTERFACE"}
GENERATED = {"docking.h", "dock_fault_topic.h"}  # idlc's output of idl/*.idl
MAX_LINES = 600
PRIVATE = {"dock_exec_impl.h"}  # the executor's own: what a node may ask is in dock_exec.h
SOURCES = (".c", ".h", ".cc", ".cpp", ".hpp")


def headers_in(folder):
    return {f for f in os.listdir(folder) if f.endswith(".h")} if os.path.isdir(folder) else set()


def private_includes(src):
    """Every file outside dds/ that includes one of the framework's private headers."""
    bad = []
    for root, dirs, files in os.walk(src):
        # not dds/ itself; build trees, hidden folders and fetched packages hold no source of the project
        top = os.path.abspath(root) == os.path.abspath(src)
        dirs[:] = [d for d in dirs if not d.startswith((".", "build")) and d != "node_modules" and not (top and d == "dds")]
        for f in sorted(files):
            if not f.endswith(SOURCES):
                continue
            path = os.path.join(root, f)
            with open(path, encoding="utf-8", errors="replace") as h:
                for inc in re.findall(r'^\s*#\s*include\s+[<"]([^">]+)[">]', h.read(), re.M):
                    if os.path.basename(inc) in PRIVATE:
                        bad.append("%s includes \"%s\": the executor's private header (a node uses dock_exec.h)"
                                   % (os.path.relpath(path, src), inc))
    return bad


def main(src):
    dds = os.path.join(src, "dds")
    allowed = headers_in(dds) | headers_in(os.path.join(src, "common")) | headers_in(os.path.join(src, "idl")) | GENERATED
    bad = []
    deps = {}
    for f in sorted(os.listdir(dds)):
        if not f.endswith((".c", ".h")):
            continue
        text = open(os.path.join(dds, f), encoding="utf-8").read()
        n = text.count("\n")
        if n > MAX_LINES:
            bad.append("dds/%s: %d lines (at most %d)" % (f, n, MAX_LINES))
        mod = f[:-2]
        for inc in re.findall(r'^\s*#\s*include\s+"([^"]+)"', text, re.M):
            if f.startswith("test_") and inc in headers_in(os.path.join(src, "tests", "core")):
                continue  # a unit test's own helpers
            if inc not in allowed:
                bad.append("dds/%s includes \"%s\": not the framework's, common/'s or the IDL's" % (f, inc))
            elif inc in headers_in(dds) and inc[:-2] != mod:
                deps.setdefault(mod, set()).add(inc[:-2])
    cml = open(os.path.join(dds, "CMakeLists.txt"), encoding="utf-8").read()
    for args in re.findall(r"target_link_libraries\s*\(([^)]*)\)", cml):
        words = args.split()
        for w in words[1:]:
            if w not in ALLOWED_LINKS:
                bad.append("dds/CMakeLists.txt: %s links %s" % (words[0], w))
    # include circles: depth-first search for a back edge
    state = {}

    def visit(m, path):
        state[m] = 1
        for d in sorted(deps.get(m, ())):
            if state.get(d) == 1:
                cyc = path[path.index(d):] + [d] if d in path else [m, d]
                bad.append("include circle: " + " -> ".join(cyc))
            elif d not in state:
                visit(d, path + [d])
        state[m] = 2

    for m in sorted(deps):
        if m not in state:
            visit(m, [m])
    bad += private_includes(src)
    for b in bad:
        print(b)
    print("framework check: %d breach%s" % (len(bad), "" if len(bad) == 1 else "es"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
