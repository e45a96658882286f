#!/usr/bin/env python3
"""The SciPy peer keeps up with dock-sim's parameters (issue 29): every name `dock-sim --help-params`
lists is either accepted by bench/scipy_peer.py or in its list of deliberately absent names, with
the reason; the peer names nothing dock-sim does not list; and where both give a default as a plain
number or word, the two are the same (a peer default that drifted would compare another plant).

Usage: check_peer_params.py DOCK_SIM SCIPY_PEER   (the peer's interpreter: this one, which needs
no SciPy for --params)
Exits 0 if the two agree, 1 naming each difference, 2 if a program fails or its output cannot be read.
"""
import json
import subprocess
import sys


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        print(f"ERROR: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()[-300:]}")
        sys.exit(2)
    return r.stdout


def help_params(sim):
    """name -> default text, from the markdown table of dock-sim --help-params."""
    rows = {}
    for line in run([sim, "--help-params"]).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 4 and cells[0].startswith("`") and cells[0].endswith("`"):
            rows[cells[0].strip("`")] = cells[3]
    return rows


def same_default(text, value):
    """True unless the help's default is a plain number or word that differs from the peer's."""
    try:
        return float(text) == float(value)
    except (TypeError, ValueError):
        pass
    if " " in text or "(" in text:     # derived ("x2_0 - L0 (...)", "the planner's U_cmd"): not comparable
        return True
    return text == str(value)


def main():
    sim, peer = sys.argv[1:3]
    listed = help_params(sim)
    try:
        p = json.loads(run([sys.executable, peer, "--params"]))
        accepted, absent, defaults = set(p["accepted"]), p["absent"], p["defaults"]
    except (ValueError, KeyError) as e:
        print(f"ERROR: {peer} --params: unreadable ({e})")
        return 2
    if len(listed) < 10:
        print(f"ERROR: only {len(listed)} parameters read from {sim} --help-params: its table changed form")
        return 2
    bad = []
    for name in sorted(listed):
        if name not in accepted and name not in absent:
            bad.append(f"{name}: dock-sim lists it, the peer neither accepts it nor says why it is absent")
        elif name in accepted and name in absent:
            bad.append(f"{name}: the peer both accepts it and lists it as absent")
        elif name in absent and not absent[name].strip():
            bad.append(f"{name}: listed as absent without a reason")
    for name in sorted((accepted | set(absent)) - set(listed)):
        bad.append(f"{name}: the peer names it, dock-sim --help-params does not")
    for name in sorted(accepted & set(listed)):
        if name in defaults and not same_default(listed[name], defaults[name]):
            bad.append(f"{name}: default {listed[name]} in dock-sim, {defaults[name]} in the peer")
    print(f"{len(listed)} dock-sim parameters: {len(accepted & set(listed))} in the peer, "
          f"{len(set(absent) & set(listed))} deliberately absent ({', '.join(sorted(absent))})")
    for b in bad:
        print(f"FAIL: {b}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
