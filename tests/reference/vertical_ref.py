#!/usr/bin/python3
"""Independent numpy/SciPy reference of the vertical track model (docs/model.md §17).

Written from docs/model.md §17 only: wheelset bounce z and roll phi on two Hertz
contacts, each over a rail / sleeper / ballast chain. Coordinates are deviations from the
static equilibrium, positive downward, in the order

    q = [z, phi, z_r_L, z_s_L, z_b_L, z_r_R, z_s_R, z_b_R]

Subcommands (each reads a JSON object of parameters on stdin, SI, missing keys take the
defaults of docs/model.md §17, and prints one JSON object):

    modes              undamped natural frequencies [Hz] from the mass and stiffness
                       matrices (generalised symmetric eigenproblem, scipy.linalg.eigh)
    frf                complex amplitude of N_j - N0 [N] in the steady forced response to
                       the unbalances at the speed "v" (linear, at the static point)
    simulate           the nonlinear vertical motion (solve_ivp, DOP853), with contact
                       loss and return located as terminal events; N_j at "times"
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eigh

SIGNS = (+1.0, -1.0)  # s_L, s_R; the left contact sits at +b0
RAIL = (2, 5)         # index of the rail displacement under the left / right wheel

DEFAULTS = {
    # wheelset (docs/model.md §2)
    "m_w": 511.0, "I": 678.0, "b0": 0.716, "d": 0.850, "N0": 66.67e3, "r0": 0.4572,
    "e_L": 0.0, "e_R": 0.0, "beta": 0.0, "sigma_L": 0.0, "v": 30.0,
    # [vertical] (docs/model.md §17)
    "I_x": 678.0, "k_pz": 1.2e6, "c_pz": 4.0e3, "C_H": 1.0e11,
    "m_r": 36.0, "k_p": 65.0e6, "c_p": 75.0e3, "m_s": 125.5,
    "k_b": 137.75e6, "c_b": 58.8e3, "m_b": 531.0, "k_f": 77.5e6, "c_f": 31.15e3,
}


def params(given: dict) -> dict:
    p = dict(DEFAULTS)
    p.update(given)
    return p


def delta0(p) -> float:
    return (p["N0"] / p["C_H"]) ** (2.0 / 3.0)


def matrices(p):
    """M, C, K of the linearised chain at the static equilibrium."""
    n = 8
    M = np.diag([2 * p["m_w"], p["I_x"], p["m_r"], p["m_s"], p["m_b"], p["m_r"], p["m_s"], p["m_b"]])
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    k_hertz = 1.5 * p["C_H"] * math.sqrt(delta0(p))  # dN/d(compression) at N0

    def spring(coeffs, k, c):
        g = np.zeros(n)
        for i, a in coeffs:
            g[i] = a
        K[:, :] += k * np.outer(g, g)
        C[:, :] += c * np.outer(g, g)

    for s, r in zip(SIGNS, RAIL):
        spring([(0, 1.0), (1, s * p["d"])], p["k_pz"], p["c_pz"])       # axle box
        spring([(0, 1.0), (1, s * p["b0"]), (r, -1.0)], k_hertz, 0.0)    # Hertz
        spring([(r, 1.0), (r + 1, -1.0)], p["k_p"], p["c_p"])            # pad
        spring([(r + 1, 1.0), (r + 2, -1.0)], p["k_b"], p["c_b"])        # ballast
        spring([(r + 2, 1.0)], p["k_f"], p["c_f"])                       # subgrade
    return M, C, K, k_hertz


def modes(p):
    M, _, K, _ = matrices(p)
    w2 = eigh(K, M, eigvals_only=True)
    return {"frequencies_hz": sorted(float(math.sqrt(x) / (2 * math.pi)) for x in w2)}


def unbalance_amplitudes(p):
    """Complex amplitudes of F_u,j = m_w e_j Omega^2 cos(Omega t + sigma_j)."""
    Om = p["v"] / p["r0"]
    phase = (p["sigma_L"], p["sigma_L"] + p["beta"])
    e = (p["e_L"], p["e_R"])
    return Om, [p["m_w"] * e[j] * Om * Om * complex(math.cos(phase[j]), math.sin(phase[j])) for j in range(2)]


def frf(p):
    M, C, K, kh = matrices(p)
    Om, Fu = unbalance_amplitudes(p)
    F = np.zeros(8, dtype=complex)
    for j, s in enumerate(SIGNS):
        F[0] += Fu[j]
        F[1] += s * p["b0"] * Fu[j]
    Q = np.linalg.solve(K - Om * Om * M + 1j * Om * C, F)
    out = {}
    for j, (s, r, name) in enumerate(zip(SIGNS, RAIL, ("L", "R"))):
        dN = kh * (Q[0] + s * p["b0"] * Q[1] - Q[r])
        out["dN_" + name] = [float(dN.real), float(dN.imag)]
    return out


def vertical_rhs(t, y, p, contact, rail=(0.0, 0.0)):
    """rail: the rails' heights under the wheels [m] (+ up) on an irregular track, which add
    to the Hertz compressions (docs/model.md §28.5)."""
    q, qd = y[:8], y[8:]
    Om, _ = unbalance_amplitudes(p)
    e = (p["e_L"], p["e_R"])
    phase = (p["sigma_L"], p["sigma_L"] + p["beta"])
    acc = np.zeros(8)
    fz = 0.0
    mphi = 0.0
    for j, (s, r) in enumerate(zip(SIGNS, RAIL)):
        Fu = p["m_w"] * e[j] * Om * Om * math.cos(Om * t + phase[j])
        pen = delta0(p) + q[0] + s * p["b0"] * q[1] - q[r] + rail[j]
        # the contact branch continued smoothly as C_H pen |pen|^(1/2) up to the event
        N = p["C_H"] * pen * math.sqrt(abs(pen)) if contact[j] else 0.0
        dN = N - p["N0"]
        P = p["k_pz"] * (q[0] + s * p["d"] * q[1]) + p["c_pz"] * (qd[0] + s * p["d"] * qd[1])
        fz -= P + dN - Fu
        mphi -= s * (p["d"] * P + p["b0"] * (dN - Fu))
        pad = p["k_p"] * (q[r] - q[r + 1]) + p["c_p"] * (qd[r] - qd[r + 1])
        bal = p["k_b"] * (q[r + 1] - q[r + 2]) + p["c_b"] * (qd[r + 1] - qd[r + 2])
        sub = p["k_f"] * q[r + 2] + p["c_f"] * qd[r + 2]
        acc[r] = (dN - pad) / p["m_r"]
        acc[r + 1] = (pad - bal) / p["m_s"]
        acc[r + 2] = (bal - sub) / p["m_b"]
    acc[0] = fz / (2 * p["m_w"])
    acc[1] = mphi / p["I_x"]
    return np.concatenate([qd, acc])


def compression(p, y, j, rail=0.0):
    s, r = SIGNS[j], RAIL[j]
    return delta0(p) + y[0] + s * p["b0"] * y[1] - y[r] + rail


def loads(p, y, contact):
    out = []
    for j in range(2):
        pen = compression(p, y, j)
        out.append(p["C_H"] * max(pen, 0.0) ** 1.5 if contact[j] else 0.0)
    return out


def simulate(p, times, rtol=1e-12):
    """Vertical motion from rest at the static equilibrium, in pieces between contact events."""
    y = np.zeros(16)
    t = 0.0
    contact = [True, True]
    times = np.asarray(times, dtype=float)
    result = np.zeros((len(times), 2))
    atol = np.concatenate([np.full(8, 1e-16), np.full(8, 1e-13)])
    k = 0
    events_seen = 0
    while t < times[-1] and k < len(times):
        evs = []
        for j in range(2):
            def ev(tt, yy, pp, cc, j=j):
                return compression(pp, yy, j)
            ev.terminal = True
            ev.direction = -1.0 if contact[j] else 1.0
            evs.append(ev)
        sol = solve_ivp(vertical_rhs, (t, times[-1]), y, method="DOP853", rtol=rtol, atol=atol,
                        dense_output=True, events=evs, args=(p, tuple(contact)))
        t_end = sol.t[-1]
        while k < len(times) and times[k] <= t_end:
            result[k] = loads(p, sol.sol(times[k]), contact)
            k += 1
        y = sol.y[:, -1]
        t = t_end
        if sol.status == 1:
            for j in range(2):
                if len(sol.t_events[j]) > 0:
                    contact[j] = not contact[j]
                    events_seen += 1
    return {"N_L": result[:, 0].tolist(), "N_R": result[:, 1].tolist(), "events": events_seen}


def main() -> int:
    if len(sys.argv) != 2 or sys.argv[1] not in ("modes", "frf", "simulate"):
        print(__doc__, file=sys.stderr)
        return 2
    given = json.load(sys.stdin)
    p = params({k: v for k, v in given.items() if k != "times"})
    if sys.argv[1] == "modes":
        out = modes(p)
    elif sys.argv[1] == "frf":
        out = frf(p)
    else:
        out = simulate(p, given["times"])
    json.dump(out, sys.stdout)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
