#!/usr/bin/python3
"""SciPy reference for the frictional work per wear segment and the wear loop (docs/model.md §8).

Built on wheelset_ref.py (same folder, unchanged), which was written from the model
specification (docs/model.md §1-7) only, for round new wheels. This file wraps it with what the wear issue
needs, again derived from docs/model.md §8 alone and not from the C++ sources:

  * worn wheels (docs/model.md §3): R_j(sigma) is the periodic cubic spline (scipy
    CubicSpline, bc 'periodic') through the segment radii at the segment centres
    (k + 1/2) * 2 pi / n_seg; rbar = mean of both wheels' mean segment radii,
    Omega = v / rbar. wheelset_ref is used with r0 := rbar (so that its Omega, its
    unbalance and its conicity term use rbar), and the creepage gets the extra term
    (rbar - R_j(sigma_c)) / rbar;
  * P_j = -v (F_x,j xi_x,j + F_y,j xi_y,j) (docs/model.md §8), integrated as two extra
    state components, segment passage by segment passage;
  * the segment of a passage is found from sigma_c = (-Omega t) mod 2 pi (docs/model.md §1)
    at the middle of the passage;
  * the wear loop (docs/model.md §8): dr = k_w Wbar / (rho r0 alpha c), N = max_depth /
    max dr, clipped to the requested distance (distance per revolution 2 pi rbar),
    profile -= N dr, next step from the carried state with the clock restarted at 0.

Scope: left GPE at sigma = 0 (gpe_angle = 0), no flange contact (checked), and the
snapshot interval equal to the distance (so that only the end clips a step).

    /usr/bin/python3 wear_ref.py --wheelset BIN --scenario SCEN.toml --workdir DIR [--rtol 1e-6]

runs `BIN wear SCEN.toml --out DIR/cpp` and replays its wear steps (at most
--max-steps, default 2): it starts from the C++ profile at distance 0
(profile_snapshots.csv) and the initial state of summary.json, and compares
  * the first and the last step's frictional work with frictional_work.csv and
  * (if the whole run was replayed) the final profiles with profiles.csv:
err = max |cpp - ref| / max |ref| for the work, and max |cpp - ref| / max wear depth
for the profiles. Exit status 1 if any err exceeds rtol or anything failed.
"""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import wheelset_ref as ref  # noqa: E402

# absolute tolerance of the two work components [J]: the segment work is 1e-7..1e-3 J
WORK_ATOL = 1e-18
RTOL = 1e-12


class WornWheelset:
    """The wheelset of wheelset_ref on worn wheels (docs/model.md §3): radii R[2][n_seg] [m]."""

    def __init__(self, p, radii):
        self.n = p.n_seg
        self.R = np.asarray(radii, dtype=float)
        self.rbar = 0.5 * (np.mean(self.R[0]) + np.mean(self.R[1]))
        # wheelset_ref takes rbar = r0: give it r0 := rbar (Omega, unbalance, conicity term)
        self.p = p.replace(r0=self.rbar)
        self.Omega = self.p.Omega
        alpha = 2.0 * math.pi / self.n
        x = (np.arange(self.n + 1) + 0.5) * alpha
        self.spline = [CubicSpline(x, np.append(r, r[0]), bc_type="periodic") for r in self.R]
        self.round = [bool(np.all(r == r[0])) for r in self.R]

    def radius(self, j, sigma):
        if self.round[j]:
            return self.R[j][0]
        alpha = 2.0 * math.pi / self.n
        s = (sigma - 0.5 * alpha) % (2.0 * math.pi) + 0.5 * alpha  # into the spline's period
        return float(self.spline[j](s))

    def forces(self, t, s):
        p = self.p
        y = float(s[1])
        xi_x_L, xi_x_R, xi_y_L, xi_y_R = ref.creepages(p, s)  # with rbar, round wheels
        sigma_c = (-self.Omega * t) % (2.0 * math.pi)
        xi_x_L += (self.rbar - self.radius(0, sigma_c)) / self.rbar  # worn-radius term
        xi_x_R += (self.rbar - self.radius(1, sigma_c)) / self.rbar
        Fcx_L, Fcx_R, N_L, N_R = ref.unbalance(p, t)
        Fx_L, Fy_L = ref.creep_force(p, xi_x_L, xi_y_L, N_L)
        Fx_R, Fy_R = ref.creep_force(p, xi_x_R, xi_y_R, N_R)
        return dict(xi_x_L=xi_x_L, xi_x_R=xi_x_R, xi_y_L=xi_y_L, xi_y_R=xi_y_R,
                    Fcx_L=Fcx_L, Fcx_R=Fcx_R, N_L=N_L, N_R=N_R, Fx_L=Fx_L, Fx_R=Fx_R,
                    Fy_L=Fy_L, Fy_R=Fy_R, F_T=ref.flange_force(p, y))

    def rhs(self, t, z):
        f = self.forces(t, z[:6])
        xdd, ydd, pdd = ref._accelerations(self.p, z[:6], f)
        v = self.p.v
        P_L = -v * (f["Fx_L"] * f["xi_x_L"] + f["Fy_L"] * f["xi_y_L"])
        P_R = -v * (f["Fx_R"] * f["xi_x_R"] + f["Fy_R"] * f["xi_y_R"])
        return np.array([z[3], z[4], z[5], xdd, ydd, pdd, P_L, P_R])


def segment_work(w, state0, settle, n_rev):
    """Mean work per segment and revolution (2 x n_seg) [J] and the end state."""
    n = w.n
    T_rev = 2.0 * math.pi / w.Omega
    alpha = 2.0 * math.pi / n
    atol = np.concatenate([ref.DEFAULT_ATOL, [WORK_ATOL, WORK_ATOL]])
    s = np.asarray(state0, dtype=float)

    def piece(t0, t1, s):
        sol = solve_ivp(w.rhs, (t0, t1), np.concatenate([s, [0.0, 0.0]]), method="DOP853",
                        rtol=RTOL, atol=atol)
        if sol.status != 0:
            raise RuntimeError(f"integration failed at t = {t0}: {sol.message}")
        if np.max(np.abs(sol.y[1])) > w.p.delta:
            raise RuntimeError("flange contact: outside this reference's scope")
        return sol.y[:, -1]

    if settle > 0:
        s = piece(0.0, settle * T_rev, s)[:6]
    W = np.zeros((2, n))
    s_begin = s.copy()
    for i in range(settle * n, (settle + n_rev) * n):
        t0, t1 = i * T_rev / n, (i + 1) * T_rev / n
        k = int(math.floor(((-w.Omega * 0.5 * (t0 + t1)) % (2.0 * math.pi)) / alpha))
        z = piece(t0, t1, s)
        W[0, k] += z[6]
        W[1, k] += z[7]
        s = z[:6]
    drift = float(np.max(np.abs(s - s_begin)) / np.max(np.abs(s_begin))) if np.any(s_begin) else 0.0
    return W / n_rev, s, drift


def read_rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--wheelset", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--max-steps", type=int, default=2)
    args = ap.parse_args(argv)

    out = os.path.join(args.workdir, "cpp")
    os.makedirs(args.workdir, exist_ok=True)
    shutil.rmtree(out, ignore_errors=True)
    r = subprocess.run([args.wheelset, "wear", args.scenario, "--out", out, "--quiet"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stderr, file=sys.stderr)
        print("wear_ref: compare: 0 passed, 1 failed (C++ run failed)")
        return 1
    with open(os.path.join(out, "summary.json")) as fh:
        js = json.load(fh)
    par, speed, initial, ws = ref.summary_input(js)
    p = ref.Params.from_dict(par, v=speed)
    if ws.get("gpe_angle", 0.0) != 0.0 or js["snapshot_interval"] < ws["distance"]:
        print("wear_ref: needs gpe_angle = 0 and output_interval = distance", file=sys.stderr)
        return 1
    n = p.n_seg
    snaps = [row for row in read_rows(os.path.join(out, "profile_snapshots.csv")) if float(row["distance_km"]) == 0.0]
    R = np.zeros((2, n))
    for row in snaps:
        R[0, int(row["segment"])] = float(row["R_L"])
        R[1, int(row["segment"])] = float(row["R_R"])
    state = [float(initial.get(k, 0.0)) for k in ref.STATE_NAMES]
    steps = int(js["wear_steps"])
    replay = min(steps, args.max_steps)

    T = p.r0 * (2.0 * math.pi / n) * p.c  # segment surface with the nominal r0 (docs/model.md §8)
    distance, D = 0.0, float(ws["distance"])
    R0 = R.copy()
    works = []
    for step in range(replay):
        w = WornWheelset(p, R)
        settle = int(ws["settle_revolutions"] if step == 0 else ws["resettle_revolutions"])
        W, state, drift = segment_work(w, state, settle, int(ws["n_rev"]))
        works.append((W, drift))
        dr = p.k_w * W / (p.rho * T)
        per_rev = 2.0 * math.pi * w.rbar
        N = float(ws["max_depth_per_step"]) / np.max(dr)
        N_end = (D - distance) / per_rev
        if N >= N_end * (1.0 - 1e-12):
            N, distance = N_end, D
        else:
            distance += N * per_rev
        R = R - N * dr

    passed = failed = 0

    def check(name, err, extra=""):
        nonlocal passed, failed
        ok = bool(np.isfinite(err)) and err <= args.rtol
        passed += ok
        failed += not ok
        print(f"  {name}: rel. err {err:.3e} {extra}{'ok' if ok else 'FAIL'}")

    print(f"wear_ref: v = {p.v} m/s, e_L = {p.e_L*1e3} mm, e_R = {p.e_R*1e3} mm, "
          f"beta = {math.degrees(p.beta):.6g} deg; {steps} C++ wear steps, {replay} replayed")
    rows = read_rows(os.path.join(out, "frictional_work.csv"))
    for label, cpp_step, (W, drift) in (("first", 1, works[0]), ("last", steps, works[-1])):
        if label == "last" and (replay != steps or steps == 1):
            continue
        C = np.zeros((2, n))
        for row in rows:
            if int(row["step"]) == cpp_step:
                C[0, int(row["segment"])] = float(row["W_L"])
                C[1, int(row["segment"])] = float(row["W_R"])
        print(f"  {label} step: state change over the averaged revolution(s) {drift:.2e} (relative)")
        for j, side in enumerate("LR"):
            err = float(np.max(np.abs(C[j] - W[j])) / np.max(np.abs(W[j])))
            check(f"W_{side} ({label} step)", err, f"max {np.max(W[j]):.6e} J, sum {np.sum(W[j]):.6e} J/rev, ")
    if replay == steps:
        rows = read_rows(os.path.join(out, "profiles.csv"))
        for j, side in enumerate("LR"):
            C = np.zeros(n)
            for row in rows:
                C[int(row["segment"])] = float(row["R_" + side])
            depth = float(np.max(R0[j] - R[j]))
            err = float(np.max(np.abs(C - R[j])) / depth)
            check(f"R_{side} (final profile)", err, f"max wear depth {depth:.4e} m, ")
    print(f"wear_ref: compare: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
