#!/usr/bin/python3
"""Independent SciPy reference for the bogie and the car (docs/model.md §29).

Written from docs/model.md §29 (coordinates §29.1, suspensions §29.2, equations §29.3) on top
of wheelset_ref.py's single-wheelset pieces (§3-§6: creepages, the Vermeulen-Johnson law,
the unbalance, the flange), without the C++ of model/vehicle/. Here the primary forces are
written in their relative form P_i = -2 s_y dy_i - 2 k_y d(dy_i)/dt of §29.2 (the C++ adds
the frame's part to §7's fixed-frame accelerations instead).

With "vertical" (the [vertical] keys of docs/model.md §17.3) every wheelset runs the track
model (§29.16): its 22 states are §1's six and vertical_ref.py's q, qdot (its own unbalance,
its own rail, sleeper and ballast), the creep forces take the Hertz loads, and the wheelset's
block is 22 long in the layout. The wheels must stay in contact (contact loss is not located
here).

Reads one JSON object on stdin and writes one on stdout:
    {"command": "trajectory" | "eigenvalues", "vehicle": "bogie" | "car",
     "wheelset": {§2 keys}, "bogie": {§29.4 keys}, "car": {§29.4 keys},
     "gpe": [[e_L, e_R, beta, sigma_L] per wheelset], "v": m/s,
     "x0": [state, §29.1 layout], "times": [s]}
trajectory: {"states": [[...] per time]} (DOP853, rtol 1e-12; the wheelsets must stay
inside the flange clearance, the flange's kink is not located here);
eigenvalues: {"re": [...], "im": [...]} of the Jacobian at x = 0 with e = 0, from the
rhs with the creep law linearised (F_x = -(G pi a b / h1) xi_x, F_y = -(G pi a b / h2) xi_y,
§4), which is linear, so that its columns at unit vectors are the Jacobian exactly.
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp

import vertical_ref as vr
import wheelset_ref as wr

BOGIE_DEFAULTS = dict(m_f=2918.9, I_fz=6780.0, I_fx=6780.0, a_b=1.074, h_p=0.0762, s_z=3.646e6, k_z=0.0,
                      k_sy=182300.0, c_sy=29200.0, h_fs=0.6584, k_sz=333300.0, c_sz=20000.0, d_s=0.68,
                      k_spsi=138720.0, c_spsi=607508.3)
CAR_DEFAULTS = dict(m_c=44388.0, I_cz=5.6e6, I_cx=2.80e5, l_c=7.5, h_cs=0.9)


class Vehicle:
    def __init__(self, js: dict):
        self.kind = js["vehicle"]
        self.n = 4 if self.kind == "car" else 2
        self.frames = self.n // 2
        self.p = wr.Params.from_dict(js.get("wheelset", {}), v=float(js["v"]))
        self.b = dict(BOGIE_DEFAULTS, **js.get("bogie", {}))
        self.c = dict(CAR_DEFAULTS, **js.get("car", {}))
        gpe = js.get("gpe", [])
        self.gpe = [tuple(gpe[i]) if i < len(gpe) else (0.0, 0.0, 0.0, 0.0) for i in range(self.n)]
        self.linear = False
        # the track model of each wheelset (§29.16): vertical_ref's parameters with its GPE
        self.vertical = None
        if "vertical" in js:
            w = js.get("wheelset", {})
            base = {k: float(w[k]) for k in ("m_w", "I", "b0", "d", "N0", "r0") if k in w}
            base.update({k: float(v) for k, v in js["vertical"].items()})
            base["v"] = float(js["v"])
            self.vertical = [vr.params(dict(base, e_L=g[0], e_R=g[1], beta=g[2], sigma_L=g[3])) for g in self.gpe]
        self.ws = 22 if self.vertical else 6  # one wheelset's states

    # §29.1 layout
    def w(self, i):
        return self.ws * i

    def f(self, k):
        return self.ws * self.n + 6 * k

    def body(self):
        return self.ws * self.n + 6 * self.frames

    def axle(self, i):
        return self.b["a_b"] if i % 2 == 0 else -self.b["a_b"]

    def pivot(self, k):
        if self.kind != "car":
            return 0.0
        return self.c["l_c"] if k == 0 else -self.c["l_c"]

    def unbalance(self, i, t):
        """§5 with the wheelset's own sigma_L: (Fcx_L, Fcx_R, N_L, N_R)."""
        e_L, e_R, beta, sigma_L = self.gpe[i]
        p = self.p
        Om = p.Omega
        th_L = Om * t + sigma_L
        th_R = th_L + beta
        Fc_L = p.m_w * e_L * Om * Om
        Fc_R = p.m_w * e_R * Om * Om
        return (-Fc_L * math.sin(th_L), -Fc_R * math.sin(th_R),
                p.N0 + Fc_L * math.cos(th_L), p.N0 + Fc_R * math.cos(th_R))

    def contact(self, i, t, s, loads=None):
        """Creep, unbalance and flange forces of wheelset i (§3-§6), on the normal loads of §5
        or, on the track model, the Hertz loads `loads`."""
        p = self.p
        xi_x_L, xi_x_R, xi_y_L, xi_y_R = wr.creepages(p, s)
        Fcx_L, Fcx_R, N_L, N_R = self.unbalance(i, t)
        if loads is not None:
            N_L, N_R = loads
        if self.linear:
            fx, fy = p.C / p.h1, p.C / p.h2
            Fx_L, Fy_L, Fx_R, Fy_R = -fx * xi_x_L, -fy * xi_y_L, -fx * xi_x_R, -fy * xi_y_R
            FT = 0.0
        else:
            Fx_L, Fy_L = wr.creep_force(p, xi_x_L, xi_y_L, N_L)
            Fx_R, Fy_R = wr.creep_force(p, xi_x_R, xi_y_R, N_R)
            FT = wr.flange_force(p, s[1])
        return Fx_L, Fx_R, Fy_L, Fy_R, Fcx_L, Fcx_R, FT

    def rhs(self, t, x):
        p, b, c = self.p, self.b, self.c
        x = np.asarray(x, dtype=float)
        dx = np.zeros_like(x)
        m, d2 = p.m, p.d * p.d
        P = [0.0] * self.n
        M = [0.0] * self.n
        for i in range(self.n):
            w, fo = self.w(i), self.f(i // 2)
            a = self.axle(i)
            X, y, psi, xd, yd, pd = x[w:w + 6]
            yf, psif, phif, ydf, pdf, phdf = x[fo:fo + 6]
            dy = y - (yf + a * psif + b["h_p"] * phif)
            dyd = yd - (ydf + a * pdf + b["h_p"] * phdf)
            P[i] = -2 * p.s_y * dy - 2 * p.k_y * dyd
            M[i] = -2 * p.s_x * d2 * (psi - psif) - 2 * p.k_x * d2 * (pd - pdf)
            loads = None
            if self.vertical:
                pv, q = self.vertical[i], x[w + 6:w + 22]
                loads = [pv["C_H"] * max(vr.compression(pv, q, j), 0.0) ** 1.5 for j in range(2)]
                dx[w + 6:w + 22] = vr.vertical_rhs(t, q, pv, (True, True))
            Fx_L, Fx_R, Fy_L, Fy_R, Fcx_L, Fcx_R, FT = self.contact(i, t, x[w:w + 6], loads)
            Fcx = Fcx_L + Fcx_R
            dx[w:w + 3] = x[w + 3:w + 6]
            dx[w + 3] = (-2 * p.s_x * X - 2 * p.k_x * xd + Fx_L + Fx_R + Fcx) / m
            dx[w + 4] = (P[i] + Fy_L + Fy_R + FT + math.sin(psi) * Fcx) / m
            dx[w + 5] = (M[i] + p.b0 * (Fx_R - Fx_L) + p.b0 * (Fcx_R - Fcx_L)) / p.I
        if self.kind == "car":
            o = self.body()
            yc, psic, phic, ydc, pdc, phdc = x[o:o + 6]
        else:
            yc = psic = phic = ydc = pdc = phdc = 0.0
        roll_p = 2 * b["s_z"] * d2
        roll_pd = 2 * b["k_z"] * d2
        roll_s = 2 * b["k_sz"] * b["d_s"] ** 2
        roll_sd = 2 * b["c_sz"] * b["d_s"] ** 2
        body_F = body_Mz = body_Mx = 0.0
        for k in range(self.frames):
            fo = self.f(k)
            yf, psif, phif, ydf, pdf, phdf = x[fo:fo + 6]
            l = self.pivot(k)
            dys = (yf - b["h_fs"] * phif) - (yc + l * psic + c["h_cs"] * phic)
            dysd = (ydf - b["h_fs"] * phdf) - (ydc + l * pdc + c["h_cs"] * phdc)
            S = -2 * b["k_sy"] * dys - 2 * b["c_sy"] * dysd
            yaw_s = -b["k_spsi"] * (psif - psic) - b["c_spsi"] * (pdf - pdc)
            roll_sec = -roll_s * (phif - phic) - roll_sd * (phdf - phdc)
            Fy = S
            Mz = yaw_s
            Mx = -b["h_fs"] * S + roll_sec
            for i in (2 * k, 2 * k + 1):
                a = self.axle(i)
                Fy += -P[i]
                Mz += -a * P[i] - M[i]
                Mx += -b["h_p"] * P[i] - roll_p * phif - roll_pd * phdf
            dx[fo:fo + 3] = x[fo + 3:fo + 6]
            dx[fo + 3] = Fy / b["m_f"]
            dx[fo + 4] = Mz / b["I_fz"]
            dx[fo + 5] = Mx / b["I_fx"]
            body_F += -S
            body_Mz += -l * S - yaw_s
            body_Mx += -c["h_cs"] * S - roll_sec
        if self.kind == "car":
            o = self.body()
            dx[o:o + 3] = x[o + 3:o + 6]
            dx[o + 3] = body_F / c["m_c"]
            dx[o + 4] = body_Mz / c["I_cz"]
            dx[o + 5] = body_Mx / c["I_cx"]
        return dx

    def size(self):
        return self.ws * self.n + 6 * self.frames + (6 if self.kind == "car" else 0)


def trajectory(js):
    veh = Vehicle(js)
    t = np.asarray(js["times"], dtype=float)
    # absolute tolerances: positions 1e-15 m/rad, rates 1e-13 (wheelset_ref.py's scales)
    wheelset = [1e-15, 1e-15, 1e-15, 1e-13, 1e-13, 1e-13] + ([1e-15] * 8 + [1e-13] * 8 if veh.vertical else [])
    bodies = [1e-15, 1e-15, 1e-15, 1e-13, 1e-13, 1e-13] * ((veh.size() - veh.ws * veh.n) // 6)
    atol = np.asarray(wheelset * veh.n + bodies)
    sol = solve_ivp(veh.rhs, (0.0, float(t[-1])), np.asarray(js["x0"], dtype=float), method="DOP853",
                    t_eval=t, rtol=1e-12, atol=atol)
    if not sol.success:
        raise RuntimeError(sol.message)
    return {"states": sol.y.T.tolist()}


def eigenvalues(js):
    veh = Vehicle(js)
    veh.gpe = [(0.0, 0.0, 0.0, 0.0)] * veh.n
    veh.linear = True
    n = veh.size()
    J = np.column_stack([veh.rhs(0.0, np.eye(n)[j]) for j in range(n)])
    ev = np.linalg.eigvals(J)
    return {"re": ev.real.tolist(), "im": ev.imag.tolist()}


def main() -> int:
    js = json.load(sys.stdin)
    out = trajectory(js) if js["command"] == "trajectory" else eigenvalues(js)
    json.dump(out, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
