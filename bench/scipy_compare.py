#!/usr/bin/python3
"""SciPy rows of bench/compare: solve_ivp (RK45, DOP853) on the independent Python
reference model (tests/reference/wheelset_ref.py), tuned to the same measured accuracy
as the C++ rows. Reads the JSON written by bench_compare (reference state, scale,
target), prints one JSON row per method on stdout."""
import json
import os
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tests", "reference"))
import wheelset_ref as ref  # noqa: E402


def main():
    cfg = json.load(open(sys.argv[1]))
    p = ref.Params()
    p.e_L = cfg["parameters"]["e_L"]
    p.e_R = cfg["parameters"]["e_R"]
    p.beta = cfg["parameters"]["beta"]
    v = cfg["speed"]
    if hasattr(p, "v"):
        p.v = v
    x0 = np.array(cfg["initial"])
    xref = np.array(cfg["reference"])
    scale = np.array(cfg["scale"])
    t_end = cfg["t_end"]
    target = cfg["target"]
    branch = ref.flange_branch(p, x0[1])

    def fun(t, s):
        return ref.rhs(t, s, p, branch)

    def run(method, rtol):
        sol = solve_ivp(fun, (0.0, t_end), x0, method=method, rtol=rtol, atol=1e-4 * rtol)
        return sol

    for method in ("RK45", "DOP853"):
        found = None
        rtol = 1e-3
        while rtol > 1e-13:
            sol = run(method, rtol)
            err = float(np.max(np.abs(sol.y[:, -1] - xref) / scale))
            if sol.success and err <= target:
                found = (rtol, sol, err)
                break
            rtol /= 1.25
        if found is None:
            print(json.dumps({"method": "scipy " + method, "setting": "target not reached",
                              "steps": 0, "error": -1, "wall_s": -1}))
            continue
        rtol, sol, err = found
        # Best of 7 (as the C++ rows take the best of their batches): a run's time swings by
        # up to 1.6x between invocations on the shared machine; the median says by how much.
        times = []
        for _ in range(7):
            t0 = time.perf_counter()
            run(method, rtol)
            times.append(time.perf_counter() - t0)
        print(json.dumps({"method": "scipy solve_ivp " + method, "setting": "rtol=%.3g" % rtol,
                          "steps": int(len(sol.t) - 1), "error": err, "wall_s": min(times),
                          "wall_median_s": float(np.median(times))}))


if __name__ == "__main__":
    main()
