#!/usr/bin/python3
"""Self-test of the SciPy reference (no C++ binary needed).

    /usr/bin/python3 selftest_ref.py

Prints one line per check and finally "selftest: N passed, M failed";
exit status 1 if any check fails.
"""

import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import traceback

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import wheelset_ref as W  # noqa: E402

PY = "/usr/bin/python3"
RESULTS = []


def check(name):
    def deco(fn):
        def run():
            t0 = time.time()
            try:
                msg = fn() or ""
                ok = True
            except AssertionError as exc:
                ok, msg = False, f"assertion: {exc}"
            except Exception:
                ok, msg = False, traceback.format_exc()
            RESULTS.append(ok)
            print(f"[{'PASS' if ok else 'FAIL'}] {name} ({time.time() - t0:.2f} s) {msg}",
                  flush=True)
        run.__name__ = fn.__name__
        CHECKS.append(run)
        return run
    return deco


CHECKS = []


def col_rel_err(a, b):
    """max over columns of max|a-b| / max|b| (columns with max|b| = 0: absolute)."""
    a, b = np.asarray(a), np.asarray(b)
    scale = np.max(np.abs(b), axis=0)
    scale[scale == 0] = 1.0
    return float(np.max(np.max(np.abs(a - b), axis=0) / scale))


SMOOTH = W.Params(e_L=0.2e-3, e_R=0.2e-3, beta=math.radians(45.0), v=25.0)
SMOOTH_Y0 = [0.0, 1e-3, 0.0, 0.0, 0.0, 0.0]
FLANGE = W.Params(v=25.0)
FLANGE_Y0 = [0.0, 12e-3, 0.0, 0.0, 0.0, 0.0]


@check("(i) rest with e = 0 gives rhs = 0")
def t_rest():
    worst = 0.0
    for v in (1.0, 25.0, 60.0, 250.0):
        p = W.Params(v=v)
        for t in (0.0, 0.123, 7.0):
            for br in (None, 0):
                worst = max(worst, float(np.max(np.abs(W.rhs(t, np.zeros(6), p, br)))))
        o = W.outputs(p, 0.3, np.zeros(6))
        for k in ("Fx_L", "Fx_R", "Fy_L", "Fy_R", "F_flange", "SumY", "P_L", "P_R", "yddot"):
            assert o[k] == 0.0, (k, o[k])
        assert o["N_L"] == p.N0 and o["N_R"] == p.N0
    assert worst == 0.0, worst
    return "max|rhs| = 0"


@check("(ii) creep law: linear slopes C/h1, C/h2; saturation mu*N; C0 at u=3")
def t_creep():
    p = W.Params()
    N = p.N0
    fx, fy = p.C / p.h1, p.C / p.h2
    xi = 1e-10   # u ~ 1e-7: relative deviation from linear ~ u/3
    Fx, Fy = W.creep_force(p, xi, 0.0, N)
    assert Fy == 0.0
    ex = abs(-Fx / xi / fx - 1.0)
    Fx2, Fy2 = W.creep_force(p, 0.0, -xi, N)
    assert Fx2 == 0.0
    ey = abs(Fy2 / xi / fy - 1.0)
    assert ex < 1e-6 and ey < 1e-6, (ex, ey)
    # combined small creepage: still linear and component-wise
    Fx3, Fy3 = W.creep_force(p, 3e-11, -4e-11, N)
    assert abs(Fx3 / (-fx * 3e-11) - 1) < 1e-6 and abs(Fy3 / (fy * 4e-11) - 1) < 1e-6
    # saturation: |F| = mu*N for u >= 3, direction opposite to (xi_x/h1, xi_y/h2)
    worst = 0.0
    for (a, b) in ((0.1, 0.0), (0.0, -0.05), (0.02, 0.03), (-1.0, 2.0)):
        for NN in (N, 0.5 * N, 2.0 * N):
            Fx, Fy = W.creep_force(p, a, b, NN)
            worst = max(worst, abs(math.hypot(Fx, Fy) / (p.mu * NN) - 1.0))
            cr = (Fx * a / p.h1 + Fy * b / p.h2)
            assert cr < 0.0
            # parallel to -(a/h1, b/h2)
            assert abs(Fx * (b / p.h2) - Fy * (a / p.h1)) <= 1e-12 * p.mu * NN
    assert worst < 1e-14, worst
    # continuity at u = 3 (value and first two derivatives -> mu N, 0, 0)
    xi3 = 3.0 * p.mu * N / p.C
    FR = lambda z: W.creep_resultant(p, z, N)
    h = 1e-6 * xi3
    assert abs(FR(xi3 * (1 - 1e-12)) / (p.mu * N) - 1) < 1e-12
    d1 = (FR(xi3) - FR(xi3 - h)) / h
    assert abs(d1) * xi3 / (p.mu * N) < 1e-5, d1
    # zero creepage and lifted wheel
    assert W.creep_force(p, 0.0, 0.0, N) == (0.0, 0.0)
    assert W.creep_force(p, 0.01, 0.01, 0.0) == (0.0, 0.0)
    assert W.creep_force(p, 0.01, 0.01, -5.0) == (0.0, 0.0)
    return f"slope errors {ex:.1e}, {ey:.1e}; saturation error {worst:.1e}"


@check("(iii) smooth case: DOP853 rtol 1e-12 vs Radau rtol 1e-10 to 1e-7")
def t_smooth():
    t = np.linspace(0.0, 2.0, 401)
    s1, n1 = W.simulate(SMOOTH, SMOOTH_Y0, t, rtol=1e-12)
    s2, n2 = W.simulate(SMOOTH, SMOOTH_Y0, t, rtol=1e-10, method="Radau",
                        atol=W.DEFAULT_ATOL * 100)
    assert n1 == 0 and n2 == 0, (n1, n2)
    e_state = col_rel_err(s2, s1)
    o1 = W.output_table(SMOOTH, t, s1)
    o2 = W.output_table(SMOOTH, t, s2)
    cols = [i for i, h in enumerate(W.CSV_HEADER) if h not in ("t", "F_flange")]
    e_out = col_rel_err(o2[:, cols], o1[:, cols])
    assert e_state < 1e-7 and e_out < 1e-7, (e_state, e_out)
    return f"state rel err {e_state:.2e}, outputs rel err {e_out:.2e}"


@check("(iv) flange case y0 = 12 mm: events > 0, rtol 1e-11 vs 1e-12 to 1e-8")
def t_flange():
    t = np.linspace(0.0, 1.0, 1001)
    s1, n1, i1 = W.simulate(FLANGE, FLANGE_Y0, t, rtol=1e-12, return_info=True)
    s2, n2, i2 = W.simulate(FLANGE, FLANGE_Y0, t, rtol=1e-11, return_info=True)
    assert n1 > 0 and n1 == n2, (n1, n2)
    dte = max(abs(a - b) for a, b in zip(i1["event_times"], i2["event_times"]))
    e = col_rel_err(s2, s1)
    o1 = W.output_table(FLANGE, t, s1)
    o2 = W.output_table(FLANGE, t, s2)
    e_out = col_rel_err(o2[:, 1:], o1[:, 1:])
    assert e < 1e-8 and e_out < 1e-8, (e, e_out)
    # starts in contact: first output has a non-zero flange force, Y_L includes it
    o = W.outputs(FLANGE, 0.0, FLANGE_Y0)
    assert abs(o["F_flange"] + FLANGE.k0 * (12e-3 - FLANGE.delta)) < 1e-9
    assert o["SumY"] == o["F_flange"]      # creep forces zero at t = 0 (no creepage)
    return f"{n1} events at {['%.6f' % q for q in i1['event_times']]}, " \
           f"max event-time diff {dte:.1e}, rel err {max(e, e_out):.2e}"


@check("flange-limited hunting (v = 220 m/s > v_cr, GPE): many events, 1e-11 vs 1e-12")
def t_flange_many():
    p = W.Params(e_L=0.2e-3, e_R=0.2e-3, beta=math.radians(45.0), v=220.0)
    y0 = [0.0, 9.0e-3, 0.0, 0.0, 0.0, 0.0]
    t = np.linspace(0.0, 1.0, 501)
    s1, n1, i1 = W.simulate(p, y0, t, rtol=1e-12, return_info=True)
    s2, n2, _ = W.simulate(p, y0, t, rtol=1e-11, return_info=True)
    assert n1 == n2 and n1 >= 6, (n1, n2)
    assert set(i1["event_branches"]) == {-1, 0, 1}     # both flanges touched
    e = col_rel_err(s2, s1)
    assert e < 1e-8, e
    return f"{n1} events, rel err {e:.2e}"


@check("mirror symmetry (e = 0): y0 -> -y0 gives y, psi -> -y, -psi and L <-> R")
def t_mirror():
    t = np.linspace(0.0, 0.5, 251)
    sp, np_ = W.simulate(FLANGE, FLANGE_Y0, t)
    sm, nm = W.simulate(FLANGE, [0.0, -12e-3, 0.0, 0.0, 0.0, 0.0], t)
    assert np_ == nm
    flip = np.array([1, -1, -1, 1, -1, -1])
    e = col_rel_err(sm * flip, sp)
    assert e < 1e-12, e
    op, om = W.outputs(FLANGE, t[37], sp[37]), W.outputs(FLANGE, t[37], sm[37])
    assert abs(op["Fx_L"] - om["Fx_R"]) <= 1e-9 * abs(op["Fx_L"]) + 1e-12
    assert abs(op["Fy_L"] + om["Fy_R"]) <= 1e-9 * abs(op["Fy_L"]) + 1e-12
    return f"rel err {e:.1e}"


@check("start exactly on the flange boundary (branch from sign of ydot)")
def t_boundary_start():
    p = FLANGE
    t = np.linspace(0.0, 0.2, 201)
    out = [0.0, p.delta, 0.0, 0.0, +0.05, 0.0]
    inw = [0.0, p.delta, 0.0, 0.0, -0.05, 0.0]
    assert W.initial_branch(p, out) == 1 and W.initial_branch(p, inw) == 0
    assert W.initial_branch(p, [0.0, -p.delta, 0.0, 0.0, -0.05, 0.0]) == -1
    _, n, info = W.simulate(p, out, t, return_info=True)
    assert n >= 1 and info["event_times"][0] > 1e-6, info["event_times"][:3]
    _, n2, info2 = W.simulate(p, inw, t, return_info=True)
    assert not info2["event_times"] or info2["event_times"][0] > 1e-6
    return f"outward start: first event at {info['event_times'][0]:.6f} s"


@check("unbalance: F_c = m_w e Omega^2, phases, wheel lift -> zero creep force, YQ = 0")
def t_unbalance():
    p = W.Params(e_L=1e-3, e_R=2e-3, beta=0.7, v=30.0)
    Om = p.v / p.r0
    t = 0.01
    Fcx_L, Fcx_R, N_L, N_R = W.unbalance(p, t)
    FcL, FcR = p.m_w * 1e-3 * Om ** 2, p.m_w * 2e-3 * Om ** 2
    assert abs(Fcx_L + FcL * math.sin(Om * t)) < 1e-9
    assert abs(Fcx_R + FcR * math.sin(Om * t + 0.7)) < 1e-9
    assert abs(N_L - p.N0 - FcL * math.cos(Om * t)) < 1e-9
    assert abs(N_R - p.N0 - FcR * math.cos(Om * t + 0.7)) < 1e-9
    assert W.unbalance(p, 0.0)[2] == p.N0 + FcL      # left mass down at t = 0
    # lift: huge eccentricity, right mass up at t = 0 (beta = pi)
    q = W.Params(e_L=0.1, e_R=0.1, beta=math.pi, v=25.0)
    s = [0.0, 1e-3, 1e-3, 0.01, 0.02, 0.01]
    o = W.outputs(q, 0.0, s)
    assert o["N_R"] <= 0.0 < o["N_L"]
    assert o["Fx_R"] == 0.0 and o["Fy_R"] == 0.0 and o["YQ_R"] == 0.0 and o["P_R"] == 0.0
    assert o["Fx_L"] != 0.0
    return ""


@check("equations of motion: rhs matches a hand evaluation at a generic state")
def t_eom():
    p = W.Params(e_L=0.3e-3, e_R=0.1e-3, beta=1.1, v=33.0)
    s = [1e-4, 9.5e-3, -2e-3, 3e-3, -0.04, 0.02]
    t = 0.037
    x, y, psi, xd, yd, pd = s
    Om = p.v / p.r0
    # creepages
    xxL = xd / p.v - p.b0 * pd / p.v + (p.r0 - (p.r0 + p.lam * y)) / p.r0
    xxR = xd / p.v + p.b0 * pd / p.v + (p.r0 - (p.r0 - p.lam * y)) / p.r0
    xy = yd / p.v - psi
    NL = p.N0 + p.m_w * p.e_L * Om ** 2 * math.cos(Om * t)
    NR = p.N0 + p.m_w * p.e_R * Om ** 2 * math.cos(Om * t + p.beta)
    FcL = -p.m_w * p.e_L * Om ** 2 * math.sin(Om * t)
    FcR = -p.m_w * p.e_R * Om ** 2 * math.sin(Om * t + p.beta)

    def vj(xx, xy_, N):
        xr = math.sqrt((xx / p.h1) ** 2 + (xy_ / p.h2) ** 2)
        u = p.G * math.pi * p.a * p.b * xr / (p.mu * N)
        FR = p.mu * N * ((u - u * u / 3 + u ** 3 / 27) if u < 3 else 1.0)
        return -FR * (xx / p.h1) / xr, -FR * (xy_ / p.h2) / xr
    FxL, FyL = vj(xxL, xy, NL)
    FxR, FyR = vj(xxR, xy, NR)
    FT = -p.k0 * (y - p.delta)
    m = 2 * p.m_w
    xdd = (-2 * p.s_x * x - 2 * p.k_x * xd + FxL + FxR + FcL + FcR) / m
    pdd = (-2 * p.s_x * p.d ** 2 * psi - 2 * p.k_x * p.d ** 2 * pd
           + p.b0 * (FxR - FxL) + p.b0 * (FcR - FcL)) / p.I
    ydd = (-2 * p.s_y * y - 2 * p.k_y * yd + FyL + FyR + FT + math.sin(psi) * (FcL + FcR)) / m
    ref = np.array([xd, yd, pd, xdd, ydd, pdd])
    got = W.rhs(t, np.array(s), p)
    e = float(np.max(np.abs(got - ref) / np.maximum(np.abs(ref), 1e-300)))
    assert e < 1e-9, (got, ref)
    o = W.outputs(p, t, s)
    assert abs(o["yddot"] - ydd) <= 1e-12 * abs(ydd)
    assert abs(o["SumY"] - (FyL + FT + FyR)) <= 1e-9 * abs(FT)
    assert abs(o["YQ_L"] - (FyL + FT) / NL) < 1e-12 and abs(o["YQ_R"] - FyR / NR) < 1e-12
    P = -p.v * (FxL * xxL + FyL * xy)
    assert P > 0 and abs(o["P_L"] / P - 1) < 1e-9
    return f"rel err {e:.1e}"


@check("linear Jacobian (e = 0) matches finite differences of rhs; v_cr reported")
def t_linear():
    p = W.Params(v=30.0)
    J = W.linear_jacobian(p)
    h = np.array([1e-10, 1e-10, 1e-10, 1e-9, 1e-9, 1e-9])
    Jn = np.zeros((6, 6))
    for k in range(6):
        dp = np.zeros(6)
        dp[k] = h[k]
        Jn[:, k] = (W.rhs(0.0, dp, p) - W.rhs(0.0, -dp, p)) / (2 * h[k])
    e = float(np.max(np.abs(Jn - J)) / np.max(np.abs(J)))
    assert e < 1e-5, e
    vcr, f = W.linear_critical_speed(W.Params())
    assert vcr is not None
    lam = np.linalg.eigvals(W.linear_jacobian(W.Params(), vcr))
    assert abs(np.max(lam.real)) < 1e-6
    return f"rel err {e:.1e}; linear v_cr (defaults) = {vcr:.4f} m/s, {f:.3f} Hz"


@check("CLI round trip: summary.json + times CSV -> OUT.csv equals direct simulate")
def t_cli():
    p = SMOOTH
    with tempfile.TemporaryDirectory() as td:
        summ = os.path.join(td, "summary.json")
        times = os.path.join(td, "ts.csv")
        out = os.path.join(td, "out.csv")
        par = p.to_dict()
        par.pop("v")
        par["an_unknown_key"] = "ignored"
        js = {"input": {"parameters": par, "run": {"speed": p.v},
                        "initial": dict(zip(W.STATE_NAMES, SMOOTH_Y0))}, "t_end": 0.5, "extra": [1, 2]}
        with open(summ, "w") as fh:
            json.dump(js, fh)
        t = np.linspace(0.0, 0.5, 51)
        with open(times, "w") as fh:
            fh.write("t,y,whatever\n")
            for q in t:
                fh.write("%.17g,0,0\n" % q)
        r = subprocess.run([PY, os.path.join(HERE, "wheelset_ref.py"), "--summary", summ,
                            "--times", times, "--out", out], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        with open(out) as fh:
            rows = list(csv.reader(fh))
        assert rows[0] == W.CSV_HEADER, rows[0]
        data = np.array([[float(c) for c in row] for row in rows[1:]])
        s, _ = W.simulate(p, SMOOTH_Y0, t)
        ref = W.output_table(p, t, s)
        assert data.shape == ref.shape
        assert np.array_equal(data, ref), np.max(np.abs(data - ref))
    return "bit-identical"


FAKE_TOOL = r'''#!/usr/bin/python3
# stand-in for the C++ tool: "fake run SCEN.toml --out DIR"; uses the reference.
import json, os, sys, tomllib, numpy as np
sys.path.insert(0, %r)
import wheelset_ref as W
assert sys.argv[1] == "run" and sys.argv[3] == "--out"
with open(sys.argv[2], "rb") as fh:
    sc = tomllib.load(fh)
if sc.get("crash"):
    sys.exit(3)
p = W.Params(v=25.0, e_L=2e-4, e_R=2e-4, beta=0.785398)
s0 = [0, sc["y0"], 0, 0, 0, 0]
t = np.linspace(0, sc["t_end"], 101)
s, _ = W.simulate(p, s0, t, rtol=sc["rtol"])
rows = W.output_table(p, t, s)
os.makedirs(sys.argv[4], exist_ok=True)
hdr = list(W.CSV_HEADER)
keep = [i for i, h in enumerate(hdr) if h not in ("P_R",)]   # one column missing
with open(os.path.join(sys.argv[4], "timeseries.csv"), "w") as fh:
    fh.write(",".join([hdr[i] for i in keep] + ["extra_col"]) + "\n")
    for r in rows:
        fh.write(",".join("%%.17g" %% r[i] for i in keep) + ",1\n")
par = p.to_dict(); v = par.pop("v")
json.dump({"input": {"parameters": par, "run": {"speed": v}, "initial": dict(zip(W.STATE_NAMES, s0))},
           "t_end": sc["t_end"], "version": "x"},
          open(os.path.join(sys.argv[4], "summary.json"), "w"))
'''


@check("compare_run.py end to end with a stand-in binary (pass, fail, crash)")
def t_compare():
    with tempfile.TemporaryDirectory() as td:
        fake = os.path.join(td, "fake_wheelset")
        with open(fake, "w") as fh:
            fh.write(FAKE_TOOL % HERE)
        os.chmod(fake, 0o755)

        def run(name, body, rtol=None):
            sc = os.path.join(td, name + ".toml")
            with open(sc, "w") as fh:
                fh.write(body)
            cmd = [PY, os.path.join(HERE, "compare_run.py"), "--wheelset", fake,
                   "--scenario", sc, "--workdir", os.path.join(td, name)]
            if rtol:
                cmd += ["--rtol", str(rtol)]
            r = subprocess.run(cmd, capture_output=True, text=True)
            return r.returncode, r.stdout.strip().splitlines()[-1], r.stdout
        rc, last, out1 = run("good", "y0 = 1e-3\nt_end = 0.5\nrtol = 1e-12\n")
        assert rc == 0 and last == "compare: 22 passed, 0 failed", (rc, last, out1)
        rc, last, out2 = run("coarse", "y0 = 1e-3\nt_end = 0.5\nrtol = 1e-4\n", rtol=1e-9)
        assert rc == 1 and last.startswith("compare: ") and " 0 failed" not in last, (rc, last)
        rc, last, _ = run("crash", "crash = true\n")
        assert rc == 1 and last == "compare: 0 passed, 1 failed", (rc, last)
    return "good -> exit 0, coarse -> '%s', crash -> exit 1" % out2.strip().splitlines()[-1]


def main():
    t0 = time.time()
    for c in CHECKS:
        c()
    n_ok = sum(RESULTS)
    n_bad = len(RESULTS) - n_ok
    print(f"(total {time.time() - t0:.1f} s)")
    print(f"selftest: {n_ok} passed, {n_bad} failed")
    return 1 if n_bad else 0


if __name__ == "__main__":
    sys.exit(main())
