#!/usr/bin/python3
"""Independent SciPy reference ("oracle") for the wheelset dynamics model.

Written from the model specification only (docs/model.md §1-7, and §14 for the contact
models, with the single-patch laws of contact_ref.py), deliberately without looking at the
C++ implementation.  Scope: new (uniformly round) wheels, so the
radius profile is r0 everywhere and rbar = r0; no wear.

State vector used here (NOT the paper's order):
    s = [x, y, psi, xdot, ydot, psidot],   time t kept separately, t0 = 0.

Importable module and command-line tool:

    /usr/bin/python3 wheelset_ref.py --summary SUMMARY.json --times CSV --out OUT.csv

reads the C++ tool's summary.json (parameters, speed, initial_state, t_end),
takes the report times from the `t` column of CSV, and writes OUT.csv.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import sys
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

import contact_ref

S_L, S_R = +1.0, -1.0  # sign factors of the left / right wheel (docs/model.md §1)

STATE_NAMES = ["x", "y", "psi", "xdot", "ydot", "psidot"]
OUTPUT_NAMES = ["N_L", "N_R", "Fx_L", "Fx_R", "Fy_L", "Fy_R", "F_flange",
                "YQ_L", "YQ_R", "SumY", "P_L", "P_R", "yddot",
                "xi_x_L", "xi_x_R", "xi_y_L", "xi_y_R"]
CSV_HEADER = ["t"] + STATE_NAMES + OUTPUT_NAMES

# Default absolute tolerances per state component, chosen from the physical
# scales of the problem (positions ~1e-3 m / yaw ~1e-3 rad, velocities ~
# position * frequency with frequencies 10..1000 1/s):
#   x, y [m], psi [rad]                 : 1e-15  (a femtometre / femtoradian)
#   xdot, ydot [m/s], psidot [rad/s]    : 1e-13
# Together with rtol = 1e-12 this is far below the 1e-6 comparison tolerance.
DEFAULT_ATOL = np.array([1e-15, 1e-15, 1e-15, 1e-13, 1e-13, 1e-13])


# --------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------
@dataclass
class Params:
    """Model parameters in SI units (docs/model.md §2), plus the speed v."""
    m_w: float = 511.0          # kg, one wheel + half axle (m = 2 m_w)
    I: float = 678.0            # kg m^2, yaw inertia
    b0: float = 0.716           # m, half distance between contact points
    d: float = 0.850            # m, half spacing of the primary suspension
    a: float = 6.578e-3         # m, contact ellipse semi-axis
    b: float = 3.934e-3         # m, contact ellipse semi-axis
    G: float = 8.08e10          # N/m^2, shear modulus
    s_x: float = 1.823e6        # N/m, longitudinal stiffness per axle box
    s_y: float = 3.646e6        # N/m, lateral stiffness per axle box
    k_x: float = 2.0e3          # Ns/m, longitudinal damping per axle box
    k_y: float = 2.92e3         # Ns/m, lateral damping per axle box
    k0: float = 14.6e6          # N/m, flange stiffness
    delta: float = 9.1e-3       # m, flange clearance
    mu: float = 0.15            # friction coefficient
    N0: float = 66.67e3         # N, static normal load per wheel
    h1: float = 0.54219         # Vermeulen-Johnson coefficient, longitudinal
    h2: float = 0.60252         # Vermeulen-Johnson coefficient, lateral
    r0: float = 0.4572          # m, nominal rolling radius
    lam: float = 0.05           # conicity (key "lambda" in files)
    e_L: float = 0.0            # m, gravity point eccentricity, left wheel
    e_R: float = 0.0            # m, gravity point eccentricity, right wheel
    beta: float = 0.0           # rad, phase angle between the two GPEs
    rho: float = 7850.0         # kg/m^3 (wear only)
    k_w: float = 5.3e-9         # kg/J (wear only)
    c: float = 13.156e-3        # m, worn band width (wear only)
    n_seg: int = 60             # wear segments (wear only)
    v: float = 25.0             # m/s, forward speed
    patch: str = "fixed"        # contact patch: "fixed" or "hertz" (docs/model.md §14)
    # the contact model of docs/model.md §14 (the [contact] section)
    law: str = "vermeulen_johnson"  # creep law, one of contact_ref.LAWS
    spin: bool = False          # the spin creepage of the coned wheel enters the law
    kalker: dict | None = None  # C11, C22, C23, C33 at a/b and poisson (the laws on Kalker's)
    polach: dict | None = None  # mu0, kA, kS, A, B
    fastsim_nx: int = 40
    fastsim_ny: int = 40

    # derived quantities -------------------------------------------------
    @property
    def m(self) -> float:
        return 2.0 * self.m_w

    @property
    def rbar(self) -> float:
        return self.r0          # new wheels

    @property
    def Omega(self) -> float:
        return self.v / self.rbar

    @property
    def C(self) -> float:
        """G*pi*a*b [N]; linear creep coefficients are C/h1 and C/h2."""
        return self.G * math.pi * self.a * self.b

    # file keys -------------------------------------------------------------
    @staticmethod
    def key_of(attr: str) -> str:
        return "lambda" if attr == "lam" else attr

    def to_dict(self) -> dict:
        return {self.key_of(f.name): getattr(self, f.name)
                for f in dataclasses.fields(self)}

    @classmethod
    def from_dict(cls, dct: dict, **overrides) -> "Params":
        """Build from a dict keyed by the parameter names of docs/model.md §2; unknown keys ignored."""
        kw = {}
        for f in dataclasses.fields(cls):
            key = cls.key_of(f.name)
            if key in dct and f.name not in CONTACT_FIELDS:
                kw[f.name] = (int(dct[key]) if f.name == "n_seg" else
                              str(dct[key]) if f.name == "patch" else float(dct[key]))
        kw.update(overrides)
        return cls(**kw)

    def replace(self, **kw) -> "Params":
        return dataclasses.replace(self, **kw)


# The contact model's fields of Params: from the [contact] section, never from a parameter key.
CONTACT_FIELDS = {"law", "spin", "kalker", "polach", "fastsim_nx", "fastsim_ny"}

# Parameters that influence the dynamics (the rest only matter for wear).
DYNAMIC_KEYS = ["m_w", "I", "b0", "d", "a", "b", "G", "s_x", "s_y", "k_x",
                "k_y", "k0", "delta", "mu", "N0", "h1", "h2", "r0", "lambda",
                "e_L", "e_R", "beta"]
WEAR_KEYS = ["rho", "k_w", "c", "n_seg"]


# --------------------------------------------------------------------------
# Model pieces
# --------------------------------------------------------------------------
def creepages(p: Params, state):
    """Creepages (docs/model.md §3): returns (xi_x_L, xi_x_R, xi_y_L, xi_y_R).

    r_j = r0 + s_j*lambda*y and rbar = r0, so (rbar - r_j)/rbar is evaluated
    in the algebraically identical, cancellation-free form -s_j*lambda*y/rbar.
    """
    _, y, psi, xd, yd, pd = (float(q) for q in state)
    v = p.v
    geo = p.lam * y / p.rbar
    xi_x_L = xd / v - S_L * p.b0 * pd / v - S_L * geo
    xi_x_R = xd / v - S_R * p.b0 * pd / v - S_R * geo
    xi_y = yd / v - psi
    return xi_x_L, xi_x_R, xi_y, xi_y


def creep_force(p: Params, xi_x: float, xi_y: float, N: float):
    """Vermeulen-Johnson creep force on the wheelset (docs/model.md §4): (F_x, F_y).

    Zero if the wheel has lifted (N <= 0) or if xi_R == 0.  Uses
    F_R/xi_R = C*(1 - u/3 + u^2/27) (u < 3), which is the printed law
    divided by xi_R without a 0/0 at small creepage.
    """
    if N <= 0.0:
        return 0.0, 0.0
    qx = xi_x / p.h1
    qy = xi_y / p.h2
    xi_R = math.hypot(qx, qy)
    if xi_R == 0.0:
        return 0.0, 0.0
    C = p.C
    if p.patch == "hertz":
        # Hertz patch (docs/model.md §14): a, b ~ N^(1/3), so G pi a b ~ N^(2/3); a/b and
        # with it h1, h2 stay those of the static load
        C *= (N / p.N0) ** (2.0 / 3.0)
    muN = p.mu * N
    u = C * xi_R / muN
    if u < 3.0:
        g = C * (1.0 - u / 3.0 + u * u / 27.0)
    else:
        g = muN / xi_R
    return -g * qx, -g * qy


def spin_creepage(p: Params, side: float, psidot: float) -> float:
    """Spin creepage of the coned wheel on side s_j (docs/model.md §14) [1/m]; 0 without spin."""
    if not p.spin:
        return 0.0
    gamma = math.atan(p.lam)
    return psidot * math.cos(gamma) / p.v - side * math.sin(gamma) / p.rbar


def wheel_creep(p: Params, xi_x: float, xi_y: float, phi: float, N: float):
    """(F_x, F_y, M_z) of one wheel with the contact model of p (docs/model.md §14).

    Vermeulen-Johnson is creep_force above (no spin, no moment); every other law is the
    single-patch law of contact_ref.py on the patch of the load N: the Hertz patch scales
    both semi-axes with (N/N0)^(1/3), so a/b and Kalker's coefficients stay.
    """
    if p.law == "vermeulen_johnson":
        Fx, Fy = creep_force(p, xi_x, xi_y, N)
        return Fx, Fy, 0.0
    if N <= 0.0:
        return 0.0, 0.0, 0.0
    scale = (N / p.N0) ** (1.0 / 3.0) if p.patch == "hertz" else 1.0
    k = p.kalker or {}
    patch = contact_ref.Patch(law=p.law, a=p.a * scale, b=p.b * scale, N=N, mu=p.mu, G=p.G, speed=p.v,
                              C11=k.get("C11", 0.0), C22=k.get("C22", 0.0), C23=k.get("C23", 0.0),
                              C33=k.get("C33", 0.0), polach=p.polach, nx=p.fastsim_nx, ny=p.fastsim_ny)
    Fx, Fy, Mz = contact_ref.force(patch, xi_x, xi_y, phi)
    return float(Fx), float(Fy), float(Mz)


def creep_resultant(p: Params, xi_R: float, N: float) -> float:
    """F_R(xi_R) for a given resulting creepage (for tests)."""
    if N <= 0.0 or xi_R == 0.0:
        return 0.0
    u = p.C * xi_R / (p.mu * N)
    return p.mu * N * (u - u * u / 3.0 + u ** 3 / 27.0) if u < 3.0 else p.mu * N


def unbalance(p: Params, t: float):
    """Rotating unbalance (docs/model.md §5): returns (Fcx_L, Fcx_R, N_L, N_R)."""
    Om = p.Omega
    th = Om * t
    Fc_L = p.m_w * p.e_L * Om * Om
    Fc_R = p.m_w * p.e_R * Om * Om
    vt_L = th
    vt_R = th + p.beta
    return (-Fc_L * math.sin(vt_L), -Fc_R * math.sin(vt_R),
            p.N0 + Fc_L * math.cos(vt_L), p.N0 + Fc_R * math.cos(vt_R))


def flange_branch(p: Params, y: float) -> int:
    """+1 for y > delta (left wheel flanging), -1 for y < -delta, else 0."""
    if y > p.delta:
        return 1
    if y < -p.delta:
        return -1
    return 0


def flange_force(p: Params, y: float, branch: int | None = None) -> float:
    """Flange force F_T(y) (docs/model.md §6).

    With branch=None the true piecewise law is used.  With branch in
    {-1, 0, +1} that linear branch is used for every y (the branch extended
    smoothly past the kink), which is what the piecewise integrator needs.
    """
    if branch is None:
        branch = flange_branch(p, y)
    if branch > 0:
        return -p.k0 * (y - p.delta)
    if branch < 0:
        return -p.k0 * (y + p.delta)
    return 0.0


def _forces(p: Params, t: float, state, branch=None, loads=None):
    """All forces needed by the rhs and the outputs; loads: the normal loads (N_L, N_R) of
    another vertical model (the track model, track_ref.py) in place of N0 + the unbalance."""
    _, y, psi, _, _, pd = (float(q) for q in state)
    xi_x_L, xi_x_R, xi_y_L, xi_y_R = creepages(p, state)
    phi_L, phi_R = spin_creepage(p, S_L, pd), spin_creepage(p, S_R, pd)
    Fcx_L, Fcx_R, N_L, N_R = unbalance(p, t)
    if loads is not None:
        N_L, N_R = loads
    Fx_L, Fy_L, Mz_L = wheel_creep(p, xi_x_L, xi_y_L, phi_L, N_L)
    Fx_R, Fy_R, Mz_R = wheel_creep(p, xi_x_R, xi_y_R, phi_R, N_R)
    FT = flange_force(p, y, branch)
    return dict(xi_x_L=xi_x_L, xi_x_R=xi_x_R, xi_y_L=xi_y_L, xi_y_R=xi_y_R,
                phi_L=phi_L, phi_R=phi_R, Fcx_L=Fcx_L, Fcx_R=Fcx_R, N_L=N_L, N_R=N_R,
                Fx_L=Fx_L, Fx_R=Fx_R, Fy_L=Fy_L, Fy_R=Fy_R, Mz_L=Mz_L, Mz_R=Mz_R, F_T=FT)


def _accelerations(p: Params, state, f):
    """Equations of motion (docs/model.md §7): (xddot, yddot, psiddot)."""
    x, y, psi, xd, yd, pd = (float(q) for q in state)
    m = p.m
    d2 = p.d * p.d
    Fcx = f["Fcx_L"] + f["Fcx_R"]
    xdd = (-2.0 * p.s_x * x - 2.0 * p.k_x * xd
           + f["Fx_L"] + f["Fx_R"] + Fcx) / m
    pdd = (-2.0 * p.s_x * d2 * psi - 2.0 * p.k_x * d2 * pd
           + p.b0 * (f["Fx_R"] - f["Fx_L"])
           + p.b0 * (f["Fcx_R"] - f["Fcx_L"])
           + (f["Mz_L"] + f["Mz_R"] if p.spin else 0.0)) / p.I  # spin moments: §14
    ydd = (-2.0 * p.s_y * y - 2.0 * p.k_y * yd
           + f["Fy_L"] + f["Fy_R"] + f["F_T"] + math.sin(psi) * Fcx) / m
    return xdd, ydd, pdd


def rhs(t: float, state, p: Params, branch: int | None = None, loads=None) -> np.ndarray:
    """ds/dt for s = [x, y, psi, xdot, ydot, psidot].

    branch=None: true flange law; branch in {-1,0,1}: locked flange branch.
    loads: normal loads (N_L, N_R) of another vertical model (see _forces).
    """
    f = _forces(p, t, state, branch, loads)
    xdd, ydd, pdd = _accelerations(p, state, f)
    return np.array([state[3], state[4], state[5], xdd, ydd, pdd], dtype=float)


def outputs(p: Params, t: float, state) -> dict:
    """Derived outputs at one instant (true flange law)."""
    f = _forces(p, t, state, None)
    _, ydd, _ = _accelerations(p, state, f)
    y = float(state[1])
    FT = f["F_T"]
    Y_L = f["Fy_L"] + (FT if y > p.delta else 0.0)
    Y_R = f["Fy_R"] + (FT if y < -p.delta else 0.0)
    N_L, N_R = f["N_L"], f["N_R"]
    v = p.v
    return {
        "N_L": N_L, "N_R": N_R,
        "Fx_L": f["Fx_L"], "Fx_R": f["Fx_R"],
        "Fy_L": f["Fy_L"], "Fy_R": f["Fy_R"],
        "F_flange": FT,
        "YQ_L": Y_L / N_L if N_L > 0.0 else 0.0,
        "YQ_R": Y_R / N_R if N_R > 0.0 else 0.0,
        "SumY": Y_L + Y_R,
        "P_L": -v * (f["Fx_L"] * f["xi_x_L"] + f["Fy_L"] * f["xi_y_L"] + f["Mz_L"] * f["phi_L"]),
        "P_R": -v * (f["Fx_R"] * f["xi_x_R"] + f["Fy_R"] * f["xi_y_R"] + f["Mz_R"] * f["phi_R"]),
        "yddot": ydd,
        "xi_x_L": f["xi_x_L"], "xi_x_R": f["xi_x_R"],
        "xi_y_L": f["xi_y_L"], "xi_y_R": f["xi_y_R"],
    }


# --------------------------------------------------------------------------
# Piecewise-smooth integration
# --------------------------------------------------------------------------
def initial_branch(p: Params, state, t: float = 0.0) -> int:
    """Flange branch for the first piece.

    Off the boundaries: the branch of y.  Exactly on y = +-delta: decided by
    the sign of ydot (moving outwards -> contact branch, inwards -> free);
    if ydot == 0, by the sign of yddot (same on both branches there, F_T = 0);
    if that is zero too, the free branch.
    """
    y, yd = float(state[1]), float(state[4])
    for sgn in (1, -1):
        if y == sgn * p.delta:
            w = yd
            if w == 0.0:
                w = rhs(t, state, p, 0)[4]
            return sgn if sgn * w > 0.0 else 0
    return flange_branch(p, y)


def _make_events(p: Params, branch: int):
    """Terminal events leaving the current branch, with the branch they enter.

    Directional events so that a piece starting exactly on a boundary does
    not re-trigger its own starting crossing.
    """
    def up(t, s):       # y - delta
        return s[1] - p.delta

    def lo(t, s):       # y + delta
        return s[1] + p.delta

    def mk(fun, direction):
        def ev(t, s):
            return fun(t, s)
        ev.terminal = True
        ev.direction = direction
        return ev

    if branch == 0:
        return [mk(up, +1.0), mk(lo, -1.0)], [1, -1]
    if branch == 1:
        return [mk(up, -1.0)], [0]
    return [mk(lo, +1.0)], [0]


def simulate(p: Params, state0, t_eval, rtol: float = 1e-12, atol=None,
             method: str = "DOP853", t_end: float | None = None,
             return_info: bool = False, max_events: int = 1_000_000):
    """Integrate from t0 = 0 and return the states at t_eval.

    Piecewise integration: terminal events at y -+ delta = 0; inside a piece
    the flange force uses the branch valid at the start of the piece (extended
    smoothly beyond the kink), so each piece is smooth and the integrator keeps
    its order; at each event the integration restarts on the new branch.

    Returns (states, n_events) with states of shape (len(t_eval), 6) in the
    order [x, y, psi, xdot, ydot, psidot]; with return_info=True a third item,
    a dict (event_times, event_branches, nfev, pieces).
    """
    t_eval = np.atleast_1d(np.asarray(t_eval, dtype=float))
    if t_eval.size and t_eval.min() < 0.0:
        raise ValueError("t_eval must be >= 0 (t0 = 0)")
    if atol is None:
        atol = DEFAULT_ATOL
    t_stop = float(t_eval.max()) if t_eval.size else 0.0
    if t_end is not None:
        t_stop = max(t_stop, float(t_end))
    s = np.asarray(state0, dtype=float).copy()
    t = 0.0
    branch = initial_branch(p, s, t)

    pieces = []                 # (t_start, t_stop, OdeSolution)
    ev_times, ev_branches = [], []
    nfev = 0
    while t < t_stop:
        events, targets = _make_events(p, branch)
        br = branch
        sol = solve_ivp(lambda tt, ss: rhs(tt, ss, p, br), (t, t_stop), s,
                        method=method, rtol=rtol, atol=atol,
                        dense_output=True, events=events)
        if sol.status < 0:
            raise RuntimeError(f"integration failed at t={sol.t[-1]}: {sol.message}")
        nfev += sol.nfev
        pieces.append((t, float(sol.t[-1]), sol.sol))
        if sol.status == 1:
            k = next(i for i, te in enumerate(sol.t_events) if len(te))
            t_new = float(sol.t_events[k][0])
            s = np.asarray(sol.y_events[k][0], dtype=float).copy()
            branch = targets[k]
            ev_times.append(t_new)
            ev_branches.append(branch)
            if len(ev_times) > max_events:
                raise RuntimeError("too many flange events")
            t = t_new
        else:
            t = float(sol.t[-1])

    out = np.empty((t_eval.size, 6))
    if pieces:
        starts = np.array([pc[0] for pc in pieces])
        idx = np.clip(np.searchsorted(starts, t_eval, side="right") - 1,
                      0, len(pieces) - 1)
        for k in np.unique(idx):
            sel = idx == k
            a, b, so = pieces[k]
            tt = np.clip(t_eval[sel], a, b)
            out[sel] = np.atleast_2d(so(tt).T)
    else:
        out[:] = s
    result = (out, len(ev_times))
    if return_info:
        result += ({"event_times": ev_times, "event_branches": ev_branches,
                    "nfev": nfev, "pieces": len(pieces)},)
    return result


def output_table(p: Params, t_eval, states) -> np.ndarray:
    """Rows in CSV_HEADER order."""
    rows = np.empty((len(t_eval), len(CSV_HEADER)))
    for i, (t, s) in enumerate(zip(t_eval, states)):
        o = outputs(p, float(t), s)
        rows[i, 0] = t
        rows[i, 1:7] = s
        rows[i, 7:] = [o[k] for k in OUTPUT_NAMES]
    return rows


# --------------------------------------------------------------------------
# Linear analysis (extra): centred equilibrium, e = 0
# --------------------------------------------------------------------------
def linear_jacobian(p: Params, v: float | None = None) -> np.ndarray:
    """Analytic Jacobian at the centred equilibrium for e_L = e_R = 0.

    Creep law linearised: F_x,j = -(C/h1) xi_x,j, F_y,j = -(C/h2) xi_y,j.
    Flange inactive (|y| < delta).
    """
    if v is None:
        v = p.v
    fx, fy = p.C / p.h1, p.C / p.h2
    m, I, d2, b0 = p.m, p.I, p.d ** 2, p.b0
    J = np.zeros((6, 6))
    J[0, 3] = J[1, 4] = J[2, 5] = 1.0
    # xddot
    J[3, 0] = -2 * p.s_x / m
    J[3, 3] = (-2 * p.k_x - 2 * fx / v) / m
    # yddot: -2 s_y y - 2 k_y ydot - 2 fy (ydot/v - psi)
    J[4, 1] = -2 * p.s_y / m
    J[4, 4] = (-2 * p.k_y - 2 * fy / v) / m
    J[4, 2] = 2 * fy / m
    # psiddot: -2 s_x d^2 psi - 2 k_x d^2 psidot - 2 fx b0 (b0 psidot/v + lam y/r0)
    J[5, 2] = -2 * p.s_x * d2 / I
    J[5, 5] = (-2 * p.k_x * d2 - 2 * fx * b0 * b0 / v) / I
    J[5, 1] = -2 * fx * b0 * p.lam / p.rbar / I
    return J


def linear_critical_speed(p: Params, v_lo: float = 1.0, v_hi: float = 300.0,
                          n_scan: int = 600):
    """Lowest v where max Re(eig) of linear_jacobian crosses zero (e = 0).

    Returns (v_cr, hunting frequency [Hz]) or (None, None) if none found.
    """
    from scipy.optimize import brentq

    def g(v):
        return np.max(np.linalg.eigvals(linear_jacobian(p, v)).real)

    vs = np.linspace(v_lo, v_hi, n_scan)
    gs = [g(v) for v in vs]
    for i in range(1, len(vs)):
        if gs[i - 1] < 0.0 <= gs[i]:
            vc = brentq(g, vs[i - 1], vs[i], xtol=1e-12, rtol=1e-14)
            ev = np.linalg.eigvals(linear_jacobian(p, vc))
            k = np.argmax(ev.real)
            return vc, abs(ev[k].imag) / (2 * math.pi)
    return None, None


# --------------------------------------------------------------------------
# CLI
# --------------------------------------------------------------------------
def summary_input(js: dict) -> tuple[dict, float, dict, dict]:
    """(parameters, speed, initial state, wear settings) of a summary.json's "input" (the
    scenario file's layout, SI): the parameters with their [contact] as "contact" (Polach's
    constants as "polach": {mu0, kA, kS, A, B}) and, for the track model, [vertical] with
    "model" as "vertical"."""
    inp = js.get("input", {})
    par = dict(inp.get("parameters", {}))
    contact = dict(inp.get("contact", {}))
    polach = {k[len("polach_"):]: contact.pop(k) for k in list(contact) if k.startswith("polach_")}
    if polach:
        contact["polach"] = polach
    if contact:
        par["contact"] = contact
    model = inp.get("model", {})
    if "vertical" in inp or "vertical" in model:
        par["vertical"] = dict(inp.get("vertical", {}), model=model.get("vertical", "rigid"))
    return par, float(inp["run"]["speed"]) if "run" in inp else None, inp.get("initial", {}), inp.get("wear", {})


def read_summary(path: str, kalker: dict | None = None):
    """(Params, state0, t_end) from the C++ summary.json; kalker: Kalker's coefficients at the
    scenario's a/b and poisson (C11 ... C33), needed by every law but Vermeulen-Johnson."""
    with open(path) as fh:
        js = json.load(fh)
    par, speed, ini, _ = summary_input(js)
    missing = [k for k in DYNAMIC_KEYS if k not in par]
    if missing:
        raise KeyError(f"{path}: parameters missing {missing}")
    miss_w = [k for k in WEAR_KEYS if k not in par]
    if miss_w:
        print(f"wheelset_ref: note: {path} lacks wear-only parameters {miss_w};"
              " defaults used (no effect on dynamics)", file=sys.stderr)
    if speed is not None:
        v = speed
    elif "v" in par:
        v = float(par["v"])
    else:
        raise KeyError(f"{path}: no 'speed'")
    contact = par.get("contact", {})
    law = contact.get("creep_law", "vermeulen_johnson")
    if law not in contact_ref.LAWS:
        raise ValueError(f"{path}: unknown creep law {law}")
    if law != "vermeulen_johnson" and kalker is None:
        raise ValueError(f"{path}: the creep law {law} needs Kalker's coefficients (--kalker)")
    p = Params.from_dict(par, v=v, patch=contact.get("patch", "fixed"), law=law,
                         spin=bool(contact.get("spin", False)), kalker=kalker,
                         polach=dict(contact["polach"]) if "polach" in contact else None,
                         fastsim_nx=int(contact.get("fastsim_nx", 40)),
                         fastsim_ny=int(contact.get("fastsim_ny", 40)))
    state0 = [float(ini.get(k, 0.0)) for k in STATE_NAMES]
    t_end = float(js["t_end"]) if "t_end" in js else None
    return p, state0, t_end


def read_times(path: str) -> np.ndarray:
    with open(path, newline="") as fh:
        rd = csv.reader(fh)
        header = [h.strip() for h in next(rd)]
        if "t" not in header:
            raise KeyError(f"{path}: no 't' column")
        k = header.index("t")
        return np.array([float(row[k]) for row in rd if row])


def write_csv(path: str, rows: np.ndarray) -> None:
    with open(path, "w", newline="") as fh:
        fh.write(",".join(CSV_HEADER) + "\n")
        for r in rows:
            fh.write(",".join("%.17g" % q for q in r) + "\n")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--summary", required=True, help="C++ summary.json")
    ap.add_argument("--times", required=True, help="CSV whose 't' column lists report times")
    ap.add_argument("--out", required=True, help="output CSV")
    ap.add_argument("--rtol", type=float, default=1e-12)
    ap.add_argument("--method", default="DOP853")
    ap.add_argument("--kalker", help="creep.json of `wheelset creep` at the scenario's a, b and poisson: "
                                     "Kalker's coefficients (settings.kalker) for the laws built on them")
    args = ap.parse_args(argv)

    kalker = None
    if args.kalker:
        with open(args.kalker) as fh:
            kalker = json.load(fh)["settings"]["kalker"]
    p, state0, t_end = read_summary(args.summary, kalker)
    t_eval = read_times(args.times)
    states, n_ev = simulate(p, state0, t_eval, rtol=args.rtol,
                            method=args.method, t_end=t_end)
    write_csv(args.out, output_table(p, t_eval, states))
    print(f"wheelset_ref: {len(t_eval)} rows, {n_ev} flange events -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
