#!/usr/bin/python3
"""Independent SciPy reference of the whole track model (docs/model.md §17): the paper's
lateral model (wheelset_ref.py, docs/model.md §1-§7, §14) on the dynamic normal loads of
the vertical chain (vertical_ref.py: bounce and roll on two Hertz contacts over a rail /
sleeper / ballast chain each). 22 states: the lateral [x, y, psi, xdot, ydot, psidot], then
q = [z, phi, z_r_L, z_s_L, z_b_L, z_r_R, z_s_R, z_b_R] and qdot.

Integrated in smooth pieces between located events: the flange switches y = +-delta (the
branch held through a piece, as wheelset_ref.simulate does) and the contact loss and return
of each wheel (the Hertz compression crossing zero, as vertical_ref.simulate does). A lifted
wheel has no normal load and so no creep force (docs/model.md §17).

    /usr/bin/python3 track_ref.py --summary SUMMARY.json --times TIMESERIES.csv --out REF.csv

reads the C++ run's resolved parameters (summary.json, "parameters" with its "vertical"
table) and output times, and writes the reference's columns t, x, y, psi, xdot, ydot,
psidot, N_L, N_R, z, phi, z_r_L, ..., z_b_R at those times (compare_run.py --model track).
"""

from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp

import vertical_ref as vr
import wheelset_ref as wr

LATERAL = 6
VERTICAL_NAMES = ["z", "phi", "z_r_L", "z_s_L", "z_b_L", "z_r_R", "z_s_R", "z_b_R"]
HEADER = ["t"] + wr.STATE_NAMES + ["N_L", "N_R"] + VERTICAL_NAMES


def normal_loads(pv, q, contact):
    """N_j [N] of the contact branch held through the piece: the Hertz law continued smoothly
    as C_H pen |pen|^(1/2) on a contact branch, 0 on a lifted one (as vertical_ref.py)."""
    out = []
    for j in range(2):
        pen = vr.compression(pv, q, j)
        out.append(pv["C_H"] * pen * math.sqrt(abs(pen)) if contact[j] else 0.0)
    return out


def rhs(t, s, p, pv, branch, contact):
    lateral, vertical = s[:LATERAL], s[LATERAL:]
    loads = normal_loads(pv, vertical, contact)
    return np.concatenate([wr.rhs(t, lateral, p, branch, loads), vr.vertical_rhs(t, vertical, pv, contact)])


def events(p, pv, branch, contact):
    """Terminal events of the piece and what each switches: ("flange", new branch) or
    ("contact", wheel)."""
    evs, what = [], []
    flange, targets = wr._make_events(p, branch)
    for ev, target in zip(flange, targets):
        def on_state(t, s, ev=ev):
            return ev(t, s[:LATERAL])
        on_state.terminal = True
        on_state.direction = ev.direction
        evs.append(on_state)
        what.append(("flange", target))
    for j in range(2):
        def gap(t, s, j=j):
            return vr.compression(pv, s[LATERAL:], j)
        gap.terminal = True
        gap.direction = -1.0 if contact[j] else 1.0
        evs.append(gap)
        what.append(("contact", j))
    return evs, what


def simulate(p, pv, state0, times, rtol=1e-12):
    """The 22 states and the normal loads at `times`, from the lateral state0 and the
    vertical static equilibrium at t = 0."""
    times = np.asarray(times, dtype=float)
    s = np.concatenate([np.asarray(state0, dtype=float), np.zeros(16)])
    atol = np.concatenate([wr.DEFAULT_ATOL, np.full(8, 1e-16), np.full(8, 1e-13)])
    t = 0.0
    branch = wr.initial_branch(p, s[:LATERAL], 0.0)
    contact = [True, True]
    rows = np.zeros((len(times), len(HEADER)))
    k = 0
    n_events = 0
    while k < len(times):
        evs, what = events(p, pv, branch, contact)
        br, ct = branch, tuple(contact)
        sol = solve_ivp(lambda tt, ss: rhs(tt, ss, p, pv, br, ct), (t, times[-1]), s, method="DOP853",
                        rtol=rtol, atol=atol, dense_output=True, events=evs)
        if sol.status < 0:
            raise RuntimeError(f"integration failed at t={sol.t[-1]}: {sol.message}")
        t_end = float(sol.t[-1])
        while k < len(times) and (times[k] < t_end or (sol.status == 0 and times[k] <= t_end)):
            z = sol.sol(times[k])
            rows[k, 0] = times[k]
            rows[k, 1:7] = z[:LATERAL]
            rows[k, 7:9] = vr.loads(pv, z[LATERAL:], contact)
            rows[k, 9:] = z[LATERAL:LATERAL + 8]
            k += 1
        if sol.status != 1:
            break
        fired = next(i for i, te in enumerate(sol.t_events) if len(te))
        s = np.asarray(sol.y_events[fired][0], dtype=float).copy()
        kind, target = what[fired]
        if kind == "flange":
            branch = target
        else:
            contact[target] = not contact[target]
        n_events += 1
        t = float(sol.t_events[fired][0])
    return rows, n_events


def vertical_parameters(par: dict) -> dict:
    """vertical_ref's parameter dict from summary.json's resolved parameters."""
    given = {k: float(par[k]) for k in ("m_w", "I", "b0", "d", "N0", "r0", "e_L", "e_R", "beta", "sigma_L")}
    given.update({k: float(v) for k, v in par["vertical"].items() if k != "model"})
    return vr.params(given)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--summary", required=True)
    ap.add_argument("--times", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    p, state0, _ = wr.read_summary(a.summary)
    with open(a.summary) as fh:
        js = json.load(fh)
    par, speed, _, _ = wr.summary_input(js)
    if par.get("vertical", {}).get("model") != "track":
        print(f"track_ref: {a.summary}: not a run of the track model", file=sys.stderr)
        return 2
    pv = vertical_parameters(par)
    pv["v"] = speed
    rows, n_events = simulate(p, pv, state0, wr.read_times(a.times))
    with open(a.out, "w", newline="") as fh:
        fh.write(",".join(HEADER) + "\n")
        for r in rows:
            fh.write(",".join("%.17g" % q for q in r) + "\n")
    print(f"track_ref: {len(rows)} rows, {n_events} events (flange switches, contact losses and returns)",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
