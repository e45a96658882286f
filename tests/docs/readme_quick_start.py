#!/usr/bin/env python3
"""The README's "A designer's quick start" runs as written and prints what it quotes.
The section's ```ini block is written to the scenario file its commands name; each ```sh block is
run (build/bin/ mapped to BIN, in a fresh WORK folder) and must exit 0; every line of the ```text
block after it must be a line the command printed (stdout or stderr). A number in the section's
prose with a decimal point or 3 digits or more must be one of those quoted or typed, so that the
section states no figure this test does not check. Usage: readme_quick_start.py README BIN WORK"""
import os
import re
import shlex
import shutil
import subprocess
import sys

readme, bindir, work = (os.path.abspath(a) for a in sys.argv[1:4])
text = open(readme).read()
m = re.search(r"^## A designer's quick start.*?\n(.*?)(?=^## )", text, re.M | re.S)
if m is None:
    sys.exit("FAIL: no '## A designer's quick start' section in the README")
section = m.group(1)
blocks = [(b.group(1), b.group(2)) for b in re.finditer(r"^```(\w+)\n(.*?)^```$", section, re.M | re.S)]
prose = re.sub(r"^```\w+\n.*?^```$", "", section, flags=re.M | re.S)
inis = [body for kind, body in blocks if kind == "ini"]
runs = [i for i, (kind, _) in enumerate(blocks) if kind == "sh"]
if len(inis) != 1 or len(runs) < 4:
    sys.exit(f"FAIL: expected one ini block and at least 4 sh blocks, found {len(inis)} and {len(runs)}")
scenarios = set(re.findall(r"--scenario (\S+)", section))
if len(scenarios) != 1:
    sys.exit(f"FAIL: the commands name {len(scenarios)} scenario files ({sorted(scenarios)}), not one")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
with open(os.path.join(work, scenarios.pop()), "w") as f:
    f.write(inis[0])

bad = 0
typed = inis[0]
for i in runs:
    command = blocks[i][1].replace("\\\n", " ").strip()
    typed += command
    argv = shlex.split(command)
    if not argv[0].startswith("build/bin/"):
        sys.exit(f"FAIL: '{argv[0]}' is not a program of build/bin/")
    argv[0] = os.path.join(bindir, argv[0][len("build/bin/"):])
    r = subprocess.run(argv, cwd=work, capture_output=True, text=True, timeout=600)
    printed = {line.rstrip() for line in (r.stdout + r.stderr).splitlines()}
    name = " ".join(shlex.split(command)[:3])
    if r.returncode != 0:
        bad += 1
        print(f"FAIL: {name}: exit {r.returncode}\n{r.stderr}")
    quoted = blocks[i + 1][1] if i + 1 < len(blocks) and blocks[i + 1][0] == "text" else ""
    typed += quoted
    for line in filter(None, (q.rstrip() for q in quoted.splitlines())):
        ok = line in printed
        bad += not ok
        print(f"{'ok' if ok else 'FAIL'}: {name}: {line.strip()}")
for number in sorted(set(re.findall(r"(?<![\w.])\d+\.\d+|(?<![\w.])\d{3,}", prose))):
    if number not in typed:
        bad += 1
        print(f"FAIL: the prose states {number}, which no quoted output or command holds")
sys.exit(1 if bad else 0)
