#!/usr/bin/env python3
"""dock-sim against an independent reference: bench/scipy_peer.py, a SciPy solve_ivp model written
from the contract (docs/model.md) that shares no code with the C simulator.

Usage: scipy_reference.py DOCK_SIM SCIPY_PEER WORK [CASE]...   (run with an interpreter that has
SciPy: Debian's /usr/bin/python3 with python3-scipy)

Each case names what it exercises and the verdict that proves it does; for each, both programs run
the same --set list and must agree (docs/testing.md, "Independent reference"):
  verdict and impact count exactly; the sequence of CONTACT_BEGIN / CONTACT_END / CAPTURE /
  MODEL_LIMIT events kind by kind, each time within EVENT_TOL; U_rel_post_first (U+) and
  U_rel_pre within VEL_TOL.
The paper's case F runs under both readings of its initial conditions (docs/paper-figures.md):
the contract's (every spring at rest) and the literal one (x1_0 = -L0), at the velocities the
paper and dock-design name; a case that names an impact count also needs it from dock-sim.
Exits 0 if every case agrees, 1 naming each disagreement, 2 if a program fails.
"""
import json
import os
import shutil
import subprocess
import sys

# [s] the contract: two correct implementations agree to about 1e-8 s (5e-12 seen on the paper's
# cases). A wrong initial state moves events by much more: at 0.5031 m/s the events move 1.07 s per
# metre of x1_0, so an x1_0 off by 1e-8 m already reaches the tolerance (issue 29)
EVENT_TOL = 1e-8
VEL_TOL = 1e-9     # [m/s] on U+ and U_rel_pre (2e-11 seen)
COMPARED = ("CONTACT_BEGIN", "CONTACT_END", "CAPTURE", "MODEL_LIMIT")
SHORT = ["T=3", "settle_time=0.5"]  # contact at 0.86 s: a short run keeps the peer quick
CASE_A = ["m1=40", "m2=1500", "m3=2000", "m4=20"]

# name: (what it exercises, expected verdict, expected impacts or None, --set list)
CASES = {
    "first_impact_latch": ("case F at 0.7 m/s latches at impact 1", "LATCHED_FIRST_IMPACT", 1, ["U=0.7"] + SHORT),
    "multiple_impacts": ("case F at the planner's 0.556 m/s latches at impact 2", "LATCHED_MULTIPLE_IMPACTS", 2,
                         ["U=0.55618707509254461"] + SHORT),
    "rebound": ("case A's masses (e_I = 0.98) reverse the Chaser", "REBOUND", None, CASE_A + ["U=0.3", "T=4"]),
    "damped_kelvin_voigt": ("e* = 0.5: the Kelvin-Voigt force reaches zero inside the impact", "LATCHED_MULTIPLE_IMPACTS",
                            None, ["U=0.7", "e_star=0.5"] + SHORT),
    "hunt_crossley": ("contact = hc, e* = 0.6 (n = 1.5, damping over the onset rate)", "LATCHED_FIRST_IMPACT", None,
                      ["contact=hc", "e_star=0.6", "U=0.7"] + SHORT),
    "hunt_crossley_elastic": ("contact = hc, e* = 1: two impacts", "LATCHED_MULTIPLE_IMPACTS", None,
                              ["contact=hc", "U=0.7"] + SHORT),
    # without the delay this case latches at impact 1: the verdict shows the delay is applied
    "control_delay": ("a 20-period control delay (the plant gets the command of sample k - 20)", "LATCHED_MULTIPLE_IMPACTS",
                      None, ["U=0.7", "control_delay_steps=20"] + SHORT),
    # m_f != m2 needs the load cell's force term (eq. 5): it and its bias enter the law
    "load_cell": ("load_cell = ideal, m_f = 30 kg, a 5 N bias", "LATCHED_MULTIPLE_IMPACTS", 2,
                  ["U=0.7", "load_cell=ideal", "m_f=30", "load_cell_bias=5"] + SHORT),
    "actuator_limit": ("F_c_max = 100 N: the law saturates", "LATCHED_FIRST_IMPACT", 1,
                       ["U=0.7", "F_c_max=100"] + SHORT),
    # GNC thrusts from the 1.5 m standoff (accelerate, coast from 0.05 m, hold once captured);
    # x1_0 is not used by a guided approach (the base starts at rest L0 behind the probe), so the
    # two readings are one run here
    "guided": ("approach = guided at U = 0.7 m/s", "LATCHED_FIRST_IMPACT", 1,
               ["approach=guided", "U=0.7", "T=8", "settle_time=0.5"]),
}

# The paper's case F under both readings (docs/paper-figures.md): its 0.303 m/s (figure 7) and
# 0.5031 m/s (eq. 28), the literal reading's first-impact threshold 0.4698 m/s (dock-design
# --refine --set x1_0=-0.5 finds 0.46978) and 0.7 m/s. The literal reading is x1_0 = -L0 (-0.5 m):
# the paper's x1(0) = 0 with its d = x2 - x1, which is this law's d = x2 - x1 - L0 shifted by L0.
LITERAL = ["x1_0=-0.5"]
PAPER = {  # U: (contract verdict, impacts), (literal verdict, impacts)
    "0.303": (("LATCHED_MULTIPLE_IMPACTS", 3), ("LATCHED_MULTIPLE_IMPACTS", 2)),
    "0.4698": (("LATCHED_MULTIPLE_IMPACTS", 2), ("LATCHED_FIRST_IMPACT", 1)),
    "0.5031": (("LATCHED_MULTIPLE_IMPACTS", 2), ("LATCHED_FIRST_IMPACT", 1)),
    "0.7": (("LATCHED_FIRST_IMPACT", 1), ("LATCHED_FIRST_IMPACT", 1)),
}
for _U, _readings in PAPER.items():
    for (_reading, _extra), (_want, _n) in zip((("contract", []), ("literal", LITERAL)), _readings):
        # the contract's third impact at 0.303 m/s ends at 2.65 s: T = 4 s keeps it
        CASES[f"paper_{_reading}_U{_U}"] = (f"case F at {_U} m/s, {_reading} reading", _want, _n,
                                           [f"U={_U}", "T=4", "settle_time=0.5"] + _extra)


def run(cmd, timeout):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        print(f"ERROR: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()[-500:]}")
        sys.exit(2)
    return r.stdout


def events(d):
    return [(e["kind"], e["t"]) for e in d["events"] if e["kind"] in COMPARED]


def compare(name, sim, peer, want, want_n):
    bad = []
    if sim["verdict"] != want:
        bad.append(f"dock-sim's verdict {sim['verdict']}, the case needs {want}")
    if want_n is not None and sim["contacts"] != want_n:
        bad.append(f"dock-sim's {sim['contacts']} impact(s), the case needs {want_n}")
    for key in ("verdict", "contacts"):
        if sim[key] != peer[key]:
            bad.append(f"{key}: dock-sim {sim[key]}, SciPy {peer[key]}")
    es, ep = events(sim), events(peer)
    if [k for k, _ in es] != [k for k, _ in ep]:
        bad.append(f"events: dock-sim {[k for k, _ in es]}, SciPy {[k for k, _ in ep]}")
    worst_t = max((abs(a[1] - b[1]) for a, b in zip(es, ep)), default=0.0)
    if worst_t > EVENT_TOL:
        bad.append(f"an event time differs by {worst_t:.3g} s > {EVENT_TOL:g} s")
    worst_v = 0.0
    for key in ("U_rel_pre", "U_rel_post_first"):
        a, b = sim[key], peer[key]
        if (a is None) != (b is None):
            bad.append(f"{key}: dock-sim {a}, SciPy {b}")
        elif a is not None:
            worst_v = max(worst_v, abs(a - b))
    if worst_v > VEL_TOL:
        bad.append(f"U_rel_pre or U+ differs by {worst_v:.3g} m/s > {VEL_TOL:g} m/s")
    if not es:
        bad.append("no event to compare")
    print(f"{name}: {sim['verdict']}, {sim['contacts']} impact(s), {len(es)} events, worst |dt| {worst_t:.2e} s, "
          f"U+ dock-sim {sim['U_rel_post_first']} SciPy {peer['U_rel_post_first']} (|dU| {worst_v:.2e} m/s)")
    for b in bad:
        print(f"FAIL: {name}: {b}")
    return not bad


def main():
    try:
        import scipy  # noqa: F401  (the peer needs it; say so once instead of a traceback)
    except ImportError:
        print(f"FAIL: SciPy is not installed for {sys.executable} (python3-scipy, scripts/packages/core.txt)")
        return 1
    sim_bin, peer_py, work = sys.argv[1:4]
    names = sys.argv[4:] or list(CASES)
    os.makedirs(work, exist_ok=True)
    ok = True
    for name in names:
        what, want, want_n, sets = CASES[name]
        flags = [a for s in sets for a in ("--set", s)]
        out = os.path.join(work, name)
        shutil.rmtree(out, ignore_errors=True)  # dock-sim never overwrites a run: a fresh folder
        run([sim_bin, *flags, "--out", out], 30)
        with open(os.path.join(out, "summary.json")) as f:
            sim = json.load(f)
        peer = json.loads(run([sys.executable, peer_py, *flags], 60).strip().splitlines()[-1])
        print(f"-- {name}: {what}")
        ok = compare(name, sim, peer, want, want_n) and ok
    print("ok: dock-sim agrees with the SciPy reference" if ok else "FAIL: dock-sim and the SciPy reference disagree")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
