#!/usr/bin/env python3
"""The shipped docs stand alone: nothing in docs/, deploy/, scenarios/ or a README.md points to what
a clone does not have. Fails on
  - the session's shared folder (`../shared`) or its model file (plant-model.md), which do not ship;
  - issue references: "issue 12", "issues 16 and 10", "Issue 5, item 5", "item 4", a bare "#12"
    (an upstream project's "owner/repo#N" is a reference to something public, and passes; so does
    a longer number such as a quoted sequence number, "DATA #16777216");
  - a relative link that leaves the repository;
  - the same in the --help of the programs given (program output is documentation too).
Usage: check_stand_alone.py SRC [PROGRAM...]"""
import os
import re
import subprocess
import sys

SHARED = re.compile(r"\.\./shared|plant-model\.md")
ISSUE = re.compile(r"\b[Ii]ssues?\s+#?\d+|\b[Ii]tems?\s+\d+\b|(?<![\w/.#&-])#\d{1,4}\b")
LINK = re.compile(r"\]\(([^)\s]+)\)")


def shipped(src):
    for top, exts in (("docs", (".md",)), ("deploy", None), ("scenarios", (".ini",))):
        for d, _, files in os.walk(os.path.join(src, top)):
            for f in sorted(files):
                if exts is None or f.endswith(exts):
                    yield os.path.join(d, f)
    for d, dirs, files in os.walk(src):  # every other README.md, build trees and npm's left out
        dirs[:] = sorted(x for x in dirs if x not in ("docs", "deploy", ".git", "node_modules")
                         and not os.path.exists(os.path.join(d, x, "CMakeCache.txt")))
        if "README.md" in files:
            yield os.path.join(d, "README.md")


def offences(text, where, base=None, root=None):
    for n, line in enumerate(text.splitlines(), 1):
        for rx, what in ((SHARED, "points outside the clone"), (ISSUE, "an issue reference")):
            for m in rx.finditer(line):
                yield f"{where}:{n}: {what}: '{m.group(0)}' in: {line.strip()[:120]}"
        if base is None:
            continue
        for m in LINK.finditer(line):
            target = m.group(1).split("#")[0]
            if not target or re.match(r"[a-z]+:", target):
                continue
            full = os.path.realpath(os.path.join(base, target))
            if os.path.relpath(full, root).startswith(".."):
                yield f"{where}:{n}: link leaves the repository: {m.group(1)}"


src = os.path.realpath(sys.argv[1])
bad = []
files = 0
for path in shipped(src):
    try:
        text = open(path, encoding="utf-8").read()
    except UnicodeDecodeError:
        continue  # a binary file (a figure)
    files += 1
    bad += offences(text, os.path.relpath(path, src), os.path.dirname(path), src)
for prog in sys.argv[2:]:
    out = subprocess.run([prog, "--help"], capture_output=True, text=True, timeout=60)
    bad += offences(out.stdout + out.stderr, f"{os.path.basename(prog)} --help")
if files < 10:
    sys.exit(f"FAIL: only {files} shipped files found under {src}")
for b in bad:
    print("FAIL:", b)
print(f"{len(bad)} problems in {files} files and {len(sys.argv) - 2} --help texts")
sys.exit(1 if bad else 0)
