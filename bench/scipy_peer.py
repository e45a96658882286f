#!/usr/bin/python3
"""Independent SciPy peer of dock-sim's sampled plant (benchmark and cross-check, issue 2).

Implements docs/model.md (the project's model contract) from scratch, with no
code shared with the C simulator:

  state   x1 v1 x2 v2 x3 v3 x4 v4 y3 vy3
  forces  actuator F_c (+ on body 2, - on body 1), drogue link F_t, pawl spring,
          Kelvin-Voigt contact F_ix = max(0, K_i p + B_i dp), F_iy = F_ix tan(theta), or
          Hunt-Crossley (contact=hc) F_ix = max(0, K_i p^n (1 + 1.5 (1 - e_star) dp / v_in)),
          v_in the approach rate at the episode's onset (floored at 1e-12 m/s)
  gate    FREE: contact acts only while p > 0 and y3 < 0; capture at the first instant
          with p >= 0 and y3 >= 0; CAPTURED: bilateral link, F_iy = 0; MODEL_LIMIT at p = r3x
  control impedance law sampled every dt_control and held (zero-order hold), limited to
          |F_c| <= F_c_max; the load-cell term only with load_cell=ideal (reading + load_cell_bias)
  start   coast: x1 = x1_0 (default x2_0 - L0, every spring at rest; the paper's literal reading
          is x1_0 = -L0), everything moving at U; guided: at rest, the tip standoff short of A,
          GNC thrusting body 1 with (m1 + m2) v_gain (U_cmd - U_rel) within thrust_max, sampled
          and held like the controller, cut at the gap thrust_cutoff, off once captured, backing
          away at -U/2 after a rebound and keeping station at the standoff

Every period [t_k, t_k+1] is integrated with solve_ivp (DOP853, rtol 1e-12, atol 1e-14)
using terminal events for each switching condition of the current phase, restarting
the integration at each event in the new phase. A switching function that crosses
and re-crosses zero inside one solver step (invisible to a sign test at the step
ends) is caught through its extremum: each phase also watches d(g)/dt = 0, and an
extremum found on the wrong side of zero makes the peer locate the first crossing in
the solver's dense output and restart from there.

Usage:
  /usr/bin/python3 bench/scipy_peer.py [--set NAME=VALUE ...] [--runs N] [--method DOP853|Radau]
  /usr/bin/python3 bench/scipy_peer.py --params    (JSON: the names it accepts, and those of
                                                   dock-sim --help-params it leaves out, with why)

Prints one JSON object on stdout (see bench/README.md). Needs SciPy (Debian's
/usr/bin/python3 has python3-scipy).
"""

import argparse
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

# ----------------------------------------------------------------------------- parameters

DEFAULTS = {
    # chaser
    "m1": 1500.0, "m2": 40.0, "L0": 0.5, "x2_0": -0.3, "x1_0": None,
    # target
    "m3": 20.0, "m4": 2000.0, "k_t": 360.0, "b_t": 0.0, "l_t": 0.5,
    "k_ty": 100.0, "b_ty": 0.0, "r2y": 0.3, "r3x": 0.1, "theta_deg": 45.0, "x3_0": 0.3,
    # contact (K_i or t_imp, not both)
    "K_i": None, "t_imp": None, "e_star": 1.0, "hc_exponent": 1.5,
    # impedance controller
    "m_f": None, "k_f": 513.3, "b_f": None, "dt_control": 1e-3,
    "control_delay_steps": 0, "F_c_max": 10000.0, "load_cell_bias": 0.0,
    # approach (guided: GNC from the standoff) and run
    "U": 0.7, "standoff": 1.5, "thrust_max": 300.0, "thrust_cutoff": 0.05, "v_gain": 2.0,
    "T": 20.0, "settle_time": 3.0,
}
# the parameters that take a word, with the words this peer implements (all that dock-sim lists)
CHOICES = {"contact": ("kv", "hc"), "approach": ("coast", "guided"), "load_cell": ("none", "ideal")}
# dock-sim --help-params names this peer leaves out on purpose: none changes the plant or the
# controller of a run given its U. tests/reference/check_peer_params.py fails on a name of
# --help-params that is neither here nor accepted, so a new parameter cannot slip past the peer.
ABSENT = {
    "stroke_max": "a limit judged after the run (OK or FAILS); it changes neither the plant nor the controller",
    "U_max": "a limit judged after the run (OK or FAILS); it changes neither the plant nor the controller",
    "plan": "chooses U when none is given; the peer is always given U (its default 0.7 m/s is no plan)",
    "U_margin": "scales the planned U when none is given; the peer is always given U",
    "e_I_wanted": "the probe-mass design of dock-design (inverse eq. 23); no run uses it",
}
ALIASES = {"theta": "theta_deg", "e*": "e_star", "estar": "e_star", "dt": "dt_control"}
K_I_DEFAULT = 1e4


def fail(msg):
    """Bad input: one line naming what was wrong, exit 2 (common/dock_exit.h's DOCK_EXIT_USAGE)."""
    sys.stderr.write(f"scipy_peer: {msg}\n")
    sys.exit(2)


def parse_sets(assignments):
    vals = dict(DEFAULTS)
    vals.update({name: words[0] for name, words in CHOICES.items()})
    for a in assignments:
        if "=" not in a:
            fail(f"--set '{a}': expected NAME=VALUE")
        name, text = a.split("=", 1)
        name = ALIASES.get(name.strip(), name.strip())
        if name in ABSENT:
            fail(f"{name} is left out of this peer on purpose: {ABSENT[name]}")
        if name in CHOICES:
            if text.strip() not in CHOICES[name]:
                fail(f"{name} = '{text}': expected one of {', '.join(CHOICES[name])}")
            vals[name] = text.strip()
            continue
        if name not in vals:
            fail(f"unknown parameter '{name}' (known: {', '.join(sorted(vals))})")
        try:
            v = float(text)
        except ValueError:
            fail(f"{name} = '{text}': not a number")
        if not math.isfinite(v):
            fail(f"{name} = '{text}': must be finite")
        vals[name] = int(v) if name == "control_delay_steps" else v
    if vals["K_i"] is not None and vals["t_imp"] is not None:
        fail("K_i and t_imp both given: give one")
    m_f = vals["m2"] if vals["m_f"] is None else vals["m_f"]
    if vals["load_cell"] == "none" and m_f != vals["m2"]:
        # without a load cell the law has no force term (eq. 5 needs it unless m_f = m2), as in dock-sim
        fail(f"m_f = {m_f:g} differs from m2 = {vals['m2']:g}, which needs load_cell=ideal")
    return vals


def params_json():
    """What the drift test compares with dock-sim --help-params."""
    accepted = sorted(set(DEFAULTS) | set(CHOICES))
    defaults = {n: v for n, v in DEFAULTS.items() if v is not None}    # None: derived, as in dock-sim
    defaults["K_i"] = K_I_DEFAULT
    defaults.update({name: words[0] for name, words in CHOICES.items()})
    return {"accepted": accepted, "absent": dict(sorted(ABSENT.items())), "defaults": dict(sorted(defaults.items()))}


class Plant:
    """Derived constants (contract sections 2 and 4)."""

    def __init__(self, v):
        self.v = v
        self.m1, self.m2, self.m3, self.m4 = v["m1"], v["m2"], v["m3"], v["m4"]
        self.k_t, self.b_t, self.l_t = v["k_t"], v["b_t"], v["l_t"]
        self.k_ty, self.b_ty, self.r2y, self.r3x = v["k_ty"], v["b_ty"], v["r2y"], v["r3x"]
        self.tan_th = math.tan(math.radians(v["theta_deg"]))
        self.mu_i = self.m2 * self.m3 / (self.m2 + self.m3)                       # eq. 11
        if v["t_imp"] is not None:
            self.K_i = self.mu_i * math.pi ** 2 / v["t_imp"] ** 2                 # eq. 10
        else:
            self.K_i = K_I_DEFAULT if v["K_i"] is None else v["K_i"]
        e = v["e_star"]
        if not (0.0 < e <= 1.0):
            fail("e_star must be in (0, 1]")
        le = math.log(e)
        self.zeta = (0.0 - le) / math.sqrt(math.pi ** 2 + le ** 2)   # 0 (not -0) for e_star = 1
        self.B_i = 2.0 * self.zeta * math.sqrt(self.K_i * self.mu_i)
        self.B_link = 2.0 * math.sqrt(self.K_i * self.mu_i)                      # CAPTURED link damping
        # Hunt-Crossley (contract section 2): K_i in N/m^n; the damping factor 1.5 (1 - e*) over the
        # episode's onset rate v_in, set at each onset (decisions.md: floored at 1e-12 m/s)
        self.hc = v["contact"] == "hc"
        self.n = v["hc_exponent"]
        self.hc_c = 1.5 * (1.0 - e)
        self.v_in = 1.0
        if self.hc:
            self.B_i = 0.0
        self.mu_c = self.m1 * self.m2 / (self.m1 + self.m2)                       # eq. 5
        self.m_f = self.m2 if v["m_f"] is None else v["m_f"]
        self.k_f = v["k_f"]
        self.b_f = 2.0 * math.sqrt(self.m_f * self.k_f) if v["b_f"] is None else v["b_f"]  # eq. 29
        self.k_p = self.k_f * self.mu_c / self.m_f                                # eq. 7
        self.k_d = self.b_f * self.mu_c / self.m_f
        self.k_fs = self.mu_c * (1.0 / self.m2 - 1.0 / self.m_f)                  # 0 when m_f = m2
        self.L0 = v["L0"]
        self.dt = v["dt_control"]
        self.delay = int(v["control_delay_steps"])
        self.F_c_max = v["F_c_max"]
        self.load_cell = v["load_cell"] == "ideal"     # else the law has no force term (m_f = m2)
        self.bias = v["load_cell_bias"]
        self.guided = v["approach"] == "guided"

    def initial_state(self):
        v = self.v
        x3 = v["x3_0"]
        if self.guided:                              # at rest, the tip standoff short of A
            x2 = x3 - v["standoff"]
            return np.array([x2 - self.L0, 0.0, x2, 0.0, x3, 0.0, x3 + self.l_t, 0.0, -self.r2y, 0.0])
        x2, U = v["x2_0"], v["U"]
        x1 = x2 - self.L0 if v["x1_0"] is None else v["x1_0"]
        return np.array([x1, U, x2, U, x3, 0.0, x3 + self.l_t, 0.0, -self.r2y, 0.0])

    # contact force for a phase (NOCONTACT, CONTACT, CONTACT_CLAMPED, CAPTURED)
    def contact_force(self, phase, s):
        if phase == CAPTURED:
            p, dp = s[2] - s[4], s[3] - s[5]
            return self.K_i * p + self.B_link * dp, 0.0
        if phase in IN_CONTACT:
            p, dp = s[2] - s[4], s[3] - s[5]
            f = self.hc_force(p, dp) if self.hc else self.K_i * p + self.B_i * dp
            if f < 0.0:
                f = 0.0
            return f, f * self.tan_th
        return 0.0, 0.0

    def hc_force(self, p, dp):
        return self.K_i * max(p, 0.0) ** self.n * (1.0 + self.hc_c * dp / self.v_in)

    def rhs(self, phase, F_c, F_thr=0.0):
        m1, m2, m3, m4 = self.m1, self.m2, self.m3, self.m4
        k_t, b_t, l_t = self.k_t, self.b_t, self.l_t
        k_ty, b_ty, r2y = self.k_ty, self.b_ty, self.r2y
        K, B, tan_th, BL = self.K_i, self.B_i, self.tan_th, self.B_link
        kv = phase in IN_CONTACT
        link = phase == CAPTURED
        hc, hc_force = self.hc, self.hc_force

        def f(_t, s):
            x1, v1, x2, v2, x3, v3, x4, v4, y3, vy3 = s
            F_t = k_t * (l_t - (x4 - x3)) + b_t * (v3 - v4)
            if kv:
                F_ix = hc_force(x2 - x3, v2 - v3) if hc else K * (x2 - x3) + B * (v2 - v3)
                if F_ix < 0.0:
                    F_ix = 0.0
                F_iy = F_ix * tan_th
            elif link:
                F_ix = K * (x2 - x3) + BL * (v2 - v3)
                F_iy = 0.0
            else:
                F_ix = 0.0
                F_iy = 0.0
            return [v1, (F_thr - F_c) / m1,
                    v2, (F_c - F_ix) / m2,
                    v3, (F_ix - F_t) / m3,
                    v4, F_t / m4,
                    vy3, (F_iy - k_ty * (y3 + r2y) - b_ty * vy3) / m3]
        return f


# CONTACT_CLAMPED: inside an episode (p > 0, y3 < 0) while K_i p + B_i dp <= 0 (only when e_star < 1);
# same right-hand side as CONTACT (the max(0, .) clamps), different switch set.
NOCONTACT, CONTACT, CONTACT_CLAMPED, CAPTURED = "NOCONTACT", "CONTACT", "CONTACT_CLAMPED", "CAPTURED"
IN_CONTACT = (CONTACT, CONTACT_CLAMPED)


def p_of(s):
    return s[2] - s[4]


def dp_of(s):
    return s[3] - s[5]


def chaser_minus_target_com_velocity(pl, s):
    vc = (pl.m1 * s[1] + pl.m2 * s[3]) / (pl.m1 + pl.m2)
    vt = (pl.m3 * s[5] + pl.m4 * s[7]) / (pl.m3 + pl.m4)
    return vc - vt


# ----------------------------------------------------------------------------- events
#
# Each phase has a list of "switches": (name, g(s), direction, dg(t, s) or None).
# A switch fires when g crosses zero in `direction`. `dg` is g's time derivative; it is
# used as an extremum detector (dg crossing zero in -direction means g has a
# maximum (direction +1) or minimum (direction -1)); an extremum at which g has
# already passed zero in `direction` is a double crossing the step did not see.

def make_event(fun, terminal, direction):
    def ev(t, s):
        return fun(t, s)
    ev.terminal = terminal
    ev.direction = direction
    return ev


def phase_switches(pl, phase, rhs):
    r3x = pl.r3x
    sw = []
    if phase == NOCONTACT:
        # probe tip reaches point A: contact onset (y3 < 0) or capture (y3 >= 0)
        sw.append(("p_up", lambda t, s: s[2] - s[4], +1, lambda t, s: s[3] - s[5]))
    elif phase in IN_CONTACT:
        sw.append(("p_down", lambda t, s: s[2] - s[4], -1, lambda t, s: s[3] - s[5]))
        sw.append(("y3_up", lambda t, s: s[8], +1, lambda t, s: s[9]))
        sw.append(("limit", lambda t, s: s[2] - s[4] - r3x, +1, lambda t, s: s[3] - s[5]))
        if pl.hc and pl.hc_c > 0.0:
            # Hunt-Crossley force reaching zero: its factor 1 + c dp / v_in (p^n > 0 inside)
            c, vin = pl.hc_c, pl.v_in

            def g_hc(t, s):
                return 1.0 + c * (s[3] - s[5]) / vin

            def dg_hc(t, s):
                d = rhs(t, s)
                return c * (d[3] - d[5]) / vin
            sw.append(("kv_zero_down", g_hc, -1, dg_hc) if phase == CONTACT else ("kv_zero_up", g_hc, +1, dg_hc))
        elif pl.B_i > 0.0:
            # Kelvin-Voigt force reaching zero inside an episode (clamped part) and coming back:
            # the right-hand side changes form there, so the step is restarted at it.
            K, B = pl.K_i, pl.B_i

            def g_kv(t, s):
                return K * (s[2] - s[4]) + B * (s[3] - s[5])

            def dg_kv(t, s):
                d = rhs(t, s)
                return K * (d[2] - d[4]) + B * (d[3] - d[5])
            if phase == CONTACT:
                sw.append(("kv_zero_down", g_kv, -1, dg_kv))
            else:
                sw.append(("kv_zero_up", g_kv, +1, dg_kv))
    elif phase == CAPTURED:
        sw.append(("limit", lambda t, s: s[2] - s[4] - r3x, +1, lambda t, s: s[3] - s[5]))
    return sw


def integrate_piece(pl, phase, F_c, F_thr, t0, t1, s0, method):
    """Integrate in one phase from t0 towards t1; stop at the first switch.

    Returns (t_end, s_end, switch_name or None, extremum samples [(t, s)]).
    """
    rhs = pl.rhs(phase, F_c, F_thr)
    sw = phase_switches(pl, phase, rhs)
    events = []
    for _, g, d, _dg in sw:
        events.append(make_event(g, True, d))
    n_term = len(events)
    # extremum detectors for double-crossing protection (and peaks for the summary)
    for _, _g, d, dg in sw:
        events.append(make_event(dg, False, -d))
    # always record p maxima and y3 maxima (summary quantities), non-terminal
    events.append(make_event(lambda t, s: s[3] - s[5], False, -1))     # p maximum
    events.append(make_event(lambda t, s: s[9], False, -1))            # y3 maximum
    sol = solve_ivp(rhs, (t0, t1), s0, method=method, rtol=1e-12, atol=1e-14,
                    events=events, dense_output=True)
    if sol.status == -1:
        raise RuntimeError(f"solve_ivp failed at t={sol.t[-1]}: {sol.message}")
    t_end, s_end, which = sol.t[-1], sol.y[:, -1].copy(), None
    if sol.status == 1:
        # the solver stopped at the earliest terminal event of its last step
        best = None
        for i in range(n_term):
            if len(sol.t_events[i]) and (best is None or sol.t_events[i][0] < best[0]):
                best = (sol.t_events[i][0], i)
        t_end, which = best[0], sw[best[1]][0]
        s_end = sol.y_events[best[1]][0].copy()

    # double-crossing check: an extremum on the wrong side of a switching surface
    missed = None
    for j, (name, g, d, _dg) in enumerate(sw):
        te_list = sol.t_events[n_term + j]
        ye_list = sol.y_events[n_term + j]
        for te, ye in zip(te_list, ye_list):
            if te > t_end:
                break
            gv = g(te, ye)
            if (d > 0 and gv > 0.0) or (d < 0 and gv < 0.0):
                if missed is None or te < missed[0]:
                    missed = (te, j)
                break
    if missed is not None:
        te, j = missed
        name, g, d, _dg = sw[j]
        # the first crossing lies between the last solver step point before te and te
        ts = sol.t
        k = int(np.searchsorted(ts, te)) - 1
        k = max(k, 0)
        a = ts[k]
        fa = g(a, sol.sol(a))
        if fa == 0.0:
            a = a + 1e-15 * max(1.0, abs(a))
        tr = brentq(lambda tt: g(tt, sol.sol(tt)), a, te, xtol=1e-15, rtol=4 * np.finfo(float).eps)
        t_end, s_end, which = tr, sol.sol(tr), name
        s_end = np.asarray(s_end).copy()

    extrema = []
    for idx in (len(events) - 2, len(events) - 1):
        for te, ye in zip(sol.t_events[idx], sol.y_events[idx]):
            if te <= t_end:
                extrema.append((te, ye))
    return t_end, s_end, which, extrema


# ----------------------------------------------------------------------------- guidance

class Guidance:
    """The guided approach of docs/model.md (section 6), one sample at a time.

    Modes: accelerate (velocity loop to U), coast (thrust cut once the gap x3 - x2 is down to
    thrust_cutoff, so the impact is free-floating), hold (captured: no thrust), back away
    (rebound seen: velocity loop to -U/2) and station keep (back at the standoff: loop to 0).
    """

    def __init__(self, pl):
        v = pl.v
        self.pl, self.U = pl, v["U"]
        self.m_c = pl.m1 + pl.m2
        self.v_gain, self.thrust_max = v["v_gain"], v["thrust_max"]
        self.cutoff, self.standoff = v["thrust_cutoff"], v["standoff"]
        self.mode = "accelerate"

    def loop(self, v_target, u_rel):
        f = self.m_c * self.v_gain * (v_target - u_rel)
        return max(-self.thrust_max, min(self.thrust_max, f))

    def step(self, s, captured, rebound_seen):
        gap, u_rel = s[4] - s[2], chaser_minus_target_com_velocity(self.pl, s)
        if captured:
            self.mode = "hold"
        elif rebound_seen and self.mode != "station_keep":
            self.mode = "back_away"
        if self.mode == "accelerate" and gap <= self.cutoff:
            self.mode = "coast"
        if self.mode == "back_away" and gap >= self.standoff:
            self.mode = "station_keep"
        target = {"accelerate": self.U, "back_away": -0.5 * self.U, "station_keep": 0.0}.get(self.mode)
        return 0.0 if target is None else self.loop(target, u_rel)


# ----------------------------------------------------------------------------- run

def simulate(pl, method="DOP853"):
    v = pl.v
    dt = pl.dt
    eps_idx = 1e-9
    k_last = int(math.floor(v["T"] / dt + eps_idx))          # last sample at or before T
    s = pl.initial_state()
    phase = NOCONTACT
    events = []
    contacts = 0
    t_first_contact = None
    t_latch = None
    U_rel_pre = None
    U_rel_post_first = None
    model_limit = False
    max_pen = max(0.0, p_of(s))
    y3_peak_after_first = None        # tracked between end of impact 1 and start of impact 2
    tracking_y3 = False
    queue = [0.0] * pl.delay          # control_delay_steps: commands in flight
    gnc = Guidance(pl) if pl.guided else None
    k = 0
    t = 0.0

    def note_y3(val):
        nonlocal y3_peak_after_first
        if tracking_y3 and (y3_peak_after_first is None or val > y3_peak_after_first):
            y3_peak_after_first = val

    while k < k_last:
        t_k = k * dt
        t_next = (k + 1) * dt
        # controller sample at t_k: impedance law, with the load-cell force if there is a load cell
        cmd = -pl.k_p * (s[2] - s[0] - pl.L0) - pl.k_d * (s[3] - s[1])
        if pl.load_cell:
            F_meas, _ = pl.contact_force(phase, s)
            cmd += pl.k_fs * (F_meas + pl.bias)
        cmd = max(-pl.F_c_max, min(pl.F_c_max, cmd))
        # GNC sample at t_k: what it knows of the latch is what the run has seen so far
        F_thr = gnc.step(s, t_latch is not None,
                         U_rel_post_first is not None and U_rel_post_first < 0.0) if gnc else 0.0
        if pl.delay:
            queue.append(cmd)
            F_c = queue.pop(0)
        else:
            F_c = cmd
        t = t_k
        pieces = 0
        while True:
            pieces += 1
            if pieces > 1000:
                raise RuntimeError(f"more than 1000 switches in the period starting at t={t_k}")
            t_end, s_new, which, extrema = integrate_piece(pl, phase, F_c, F_thr, t, t_next, s, method)
            for te, ye in extrema:
                max_pen = max(max_pen, p_of(ye))
                note_y3(ye[8])
            max_pen = max(max_pen, p_of(s_new))
            note_y3(s_new[8])
            s, t = s_new, t_end
            if which is None:
                break
            if which == "p_up":                         # NOCONTACT: the tip reaches point A
                if s[8] < 0.0:
                    phase = CONTACT
                    contacts += 1
                    pl.v_in = max(dp_of(s), 1e-12)
                    events.append({"kind": "CONTACT_BEGIN", "t": t})
                    if contacts == 1:
                        t_first_contact = t
                        U_rel_pre = chaser_minus_target_com_velocity(pl, s)
                    if contacts == 2:
                        tracking_y3 = False
                else:
                    phase = CAPTURED
                    t_latch = t
                    events.append({"kind": "CAPTURE", "t": t})
            elif which == "p_down":                     # CONTACT ends, tip back out of A
                phase = NOCONTACT
                events.append({"kind": "CONTACT_END", "t": t})
                if contacts == 1:
                    U_rel_post_first = chaser_minus_target_com_velocity(pl, s)
                    tracking_y3 = True
                    y3_peak_after_first = s[8]
            elif which == "y3_up":                      # pawl open with the tip past A
                phase = CAPTURED
                t_latch = t
                events.append({"kind": "CAPTURE", "t": t})
                if contacts == 1:
                    U_rel_post_first = chaser_minus_target_com_velocity(pl, s)
            elif which == "kv_zero_down":               # Kelvin-Voigt force reaches zero: clamped
                phase = CONTACT_CLAMPED
            elif which == "kv_zero_up":                 # and comes back
                phase = CONTACT
            elif which == "limit":
                model_limit = True
                events.append({"kind": "MODEL_LIMIT", "t": t})
                break
            if t >= t_next:
                break
        if model_limit:
            break
        s = np.asarray(s, dtype=float)
        k += 1
        if t_latch is not None:
            k_cap = int(math.floor((t_latch + v["settle_time"]) / dt + eps_idx))
            k_last = min(k_last, max(k_cap, k))

    t_final = t if model_limit else k * dt
    if model_limit:
        verdict = "MODEL_LIMIT"
    elif t_latch is not None:
        verdict = "LATCHED_FIRST_IMPACT" if contacts <= 1 else "LATCHED_MULTIPLE_IMPACTS"
    elif U_rel_post_first is not None and U_rel_post_first < 0.0:
        verdict = "REBOUND"
    else:
        verdict = "NO_CAPTURE"
    return {
        "verdict": verdict,
        "contacts": contacts,
        "t_first_contact": t_first_contact,
        "t_latch": t_latch,
        "events": events,
        "U_rel_pre": U_rel_pre,
        "U_rel_post_first": U_rel_post_first,
        "max_penetration": max_pen,
        "y3_peak_after_first_impact": y3_peak_after_first,
        "t_end": t_final,
        "samples": k + 1,
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description="SciPy solve_ivp peer of dock-sim (coast or guided approach, Kelvin-Voigt or Hunt-Crossley)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="override a parameter (names as in dock-sim --help-params)")
    ap.add_argument("--runs", type=int, default=1, help="repeat the simulation N times (timing)")
    ap.add_argument("--method", default="DOP853", choices=["DOP853", "Radau"])
    ap.add_argument("--params", action="store_true",
                    help="print the parameters accepted and those deliberately left out (JSON), and exit")
    a = ap.parse_args(argv)
    if a.params:
        json.dump(params_json(), sys.stdout, indent=1)
        sys.stdout.write("\n")
        return 0
    if a.runs < 1:
        fail("--runs must be >= 1")
    pl = Plant(parse_sets(a.set))
    res = None
    t0 = time.perf_counter()
    for _ in range(a.runs):
        res = simulate(pl, a.method)
    elapsed = time.perf_counter() - t0
    out = dict(res)
    out["seconds"] = elapsed / a.runs
    out["seconds_total"] = elapsed
    out["runs"] = a.runs
    out["method"] = a.method
    json.dump(out, sys.stdout)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
