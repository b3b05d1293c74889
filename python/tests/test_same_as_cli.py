"""The Python module writes the CLI's files bit for bit for the same scenario and settings
(run, map, stability, wear, tolerance and its Monte Carlo, creep, life): both front ends call the same analyses and the same writers, so
any difference in bytes is a bug. The only field left out is summary.json's wall_time_s of a
run (a clock reading, different between any two runs)."""
import filecmp
import json
import os

import pytest

import wheelset
from conftest import WEAR_TOML, run_cli

RUN_TOML = """[scenario]
name = "python-vs-cli"
[parameters]
e_L = "0.2 mm"
e_R = "0.2 mm"
beta = "45 deg"
[initial]
y = "1 mm"
[run]
speed = "25 m/s"
duration = "0.4 s"
"""



@pytest.fixture
def scenario_file(tmp_path):
    def write(text, name="scenario.toml"):
        path = tmp_path / name
        path.write_text(text)
        return str(path)
    return write


def assert_same_files(py_dir, cli_dir, names):
    for name in names:
        assert filecmp.cmp(os.path.join(py_dir, name), os.path.join(cli_dir, name), shallow=False), name
    assert sorted(os.listdir(py_dir)) == sorted(n for n in os.listdir(cli_dir) if n != "checkpoint")


def without_wall_time(path):
    with open(path) as f:
        return [line for line in f if '"wall_time_s"' not in line]


def test_run(scenario_file, tmp_path):
    path = scenario_file(RUN_TOML)
    run_cli("run", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.run(wheelset.Scenario(path))
    r.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["timeseries.csv"])
    assert without_wall_time(tmp_path / "py" / "summary.json") == without_wall_time(tmp_path / "cli" / "summary.json")
    with open(tmp_path / "cli" / "summary.json") as f:
        cli_summary = json.load(f)
    assert r.summary["max_abs_y"] == cli_summary["max_abs_y"]
    assert len(r) == cli_summary["samples"]
    assert r.y[0] == 1e-3  # the scenario's initial y, exactly (1 mm is 1e-3 m)


def test_run_track_model(scenario_file, tmp_path):
    # the vertical track model (docs/model.md §17): its columns too, the same bytes as the CLI
    path = scenario_file(RUN_TOML + '[model]\nvertical = "track"\n')
    run_cli("run", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.run(wheelset.Scenario(path))
    r.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["timeseries.csv"])
    assert without_wall_time(tmp_path / "py" / "summary.json") == without_wall_time(tmp_path / "cli" / "summary.json")
    assert r.columns[-10:] == ["z", "phi", "dQ_L", "dQ_R", "z_r_L", "z_s_L", "z_b_L", "z_r_R", "z_s_R", "z_b_R"]
    assert max(abs(r.dQ_L)) > 0  # the GPE's dynamic load
    assert wheelset.run(wheelset.Scenario(scenario_file(RUN_TOML))).columns == r.columns[:-10]


def test_run_irregular_track(scenario_file, tmp_path):
    # an ERRI track (docs/model.md §28): irregularity.csv and summary.json's track object, the
    # same bytes as the CLI's; the summary dict carries the same track statistics
    path = scenario_file(RUN_TOML + '[track]\nirregularity = "erri_high"\nseed = 4\nlength = "200 m"\n')
    run_cli("run", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.run(wheelset.Scenario(path))
    r.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["timeseries.csv", "irregularity.csv", "irregularity_psd.csv"])
    assert without_wall_time(tmp_path / "py" / "summary.json") == without_wall_time(tmp_path / "cli" / "summary.json")
    with open(tmp_path / "cli" / "summary.json") as f:
        cli_track = json.load(f)["track"]
    assert r.summary["track"] == cli_track
    assert cli_track["SumY_max_N"] > 0


def test_map(scenario_file, tmp_path):
    path = scenario_file(RUN_TOML)
    # settle 2 s: long enough at 20-40 m/s (T = 0.07-0.14 s) for early decisions (docs/model.md §20)
    args = dict(speeds="20:40:3", gpe="0 mm:0.6 mm:3", beta="45 deg", settle="2 s", window="0.5 s", threads=2)
    for early, option in ((True, []), (False, ["--no-early-decisions"])):
        d = tmp_path / str(early)
        run_cli("map", path, "--out", d / "cli", "--quiet", "--no-progress", "--speeds", args["speeds"],
                "--gpe", args["gpe"], "--beta", args["beta"], "--settle", args["settle"], "--window", args["window"],
                "--threads", "2", *option)
        m = wheelset.map(wheelset.Scenario(path), early_decisions=early, **args)
        m.save(str(d / "py"))
        assert_same_files(d / "py", d / "cli", ["map.csv", "gpe_limit.csv", "summary.json"])
    # the option has an effect: runs stopped early report the numbers of their last period
    assert (tmp_path / "True" / "py" / "map.csv").read_bytes() != (tmp_path / "False" / "py" / "map.csv").read_bytes()
    assert len(m["map"]["speed"]) == 9


def test_refined_map(scenario_file, tmp_path):
    # 5 x 5 from its corners (--refine 2): a wheel lifts at 1 mm above ~170 m/s (e = N0 r0^2 /
    # (m_w v^2), docs/stability.md §8), so the corners differ: some cells are refined, others inferred
    path = scenario_file(RUN_TOML)
    args = dict(speeds="150:200:5", gpe="0 mm:1 mm:5", beta="45 deg", settle="2 s", window="0.5 s", threads=2)
    run_cli("map", path, "--out", tmp_path / "cli", "--quiet", "--no-progress", "--speeds", args["speeds"],
            "--gpe", args["gpe"], "--beta", args["beta"], "--settle", args["settle"], "--window", args["window"],
            "--threads", "2", "--refine", "2")
    m = wheelset.map(wheelset.Scenario(path), refine=2, **args)
    m.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["map.csv", "gpe_limit.csv", "summary.json"])
    inferred = list(m["map"]["inferred"])
    assert 0 < sum(inferred) < 25
    with pytest.raises(ValueError, match="refine: at most 2"):
        wheelset.map(wheelset.Scenario(path), refine=3, **args)
    assert set(m["map"]["class"]) <= {"stable", "forced_flange", "bistable", "hunting", "derailed"}


def test_life(tmp_path):
    path = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "life_egg_small.toml")
    run_cli("life", path, "--gpe", "0.3 mm:0.4 mm:2", "--beta", "90 deg:180 deg:2", "-j", "2", "--quiet",
            "--no-progress", "--out", tmp_path / "cli")
    life = wheelset.life(wheelset.Scenario(path), gpe="0.3 mm:0.4 mm:2", beta="90 deg:180 deg:2", threads=2)
    life.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["life.csv", "summary.json"])
    d = life["life"]["distance_km"]
    assert len(d) == 4 and d[2] < d[0]  # a larger GPE wears out of round sooner (docs/model.md §19)
    with pytest.raises(ValueError, match="beta"):
        wheelset.life(wheelset.Scenario(path), gpe="0.3 mm:0.4 mm:2", beta="0:3:2")
    # exact=True is --exact: the scenario's [wear] loop (docs/wear.md §8), one point
    run_cli("life", path, "--gpe", "0.3 mm:0.3 mm:1", "--beta", "90 deg:90 deg:1", "--exact", "--quiet",
            "--no-progress", "--out", tmp_path / "cli_exact")
    exact = wheelset.life(wheelset.Scenario(path), gpe="0.3 mm:0.3 mm:1", beta="90 deg:90 deg:1", exact=True)
    exact.save(str(tmp_path / "py_exact"))
    assert_same_files(tmp_path / "py_exact", tmp_path / "cli_exact", ["life.csv", "summary.json"])
    # the other loop: not the same distance, but within the 1e-5 that test_cli's life test bounds (§8)
    assert exact["life"]["distance_km"][0] != d[0]
    assert abs(exact["life"]["distance_km"][0] - d[0]) <= 1e-5 * d[0]


def test_tolerance_and_monte_carlo(scenario_file, tmp_path):
    path = scenario_file(RUN_TOML)
    runs = dict(settle="0.5 s", window="0.5 s", threads=2)
    cli_runs = ["--settle", "0.5 s", "--window", "0.5 s", "--threads", "2", "--quiet", "--no-progress"]
    run_cli("tolerance", path, "--out", tmp_path / "cli_t", "--speeds", "100:150:2", "--beta-points", "3",
            "--refine", "1", "--gpe-max", "3 mm", *cli_runs)
    t = wheelset.tolerance(wheelset.Scenario(path), speeds="100:150:2", beta_points=3, refine=1, gpe_max="3 mm",
                           **runs)
    t.save(str(tmp_path / "py_t"))
    assert_same_files(tmp_path / "py_t", tmp_path / "cli_t", ["tolerance.csv", "tolerance_phases.csv", "summary.json"])
    assert list(t["tolerance"]["limited_by"]) == ["lift", "lift"]  # below v_cr: wheel lift binds (§16.1)
    run_cli("tolerance", path, "--out", tmp_path / "cli_m", "--speeds", "100:150:2", "--monte-carlo", "8",
            "--e-tol", "1.5 mm", *cli_runs)
    m = wheelset.monte_carlo(wheelset.Scenario(path), speeds="100:150:2", samples=8, e_tol="1.5 mm", **runs)
    m.save(str(tmp_path / "py_m"))
    assert_same_files(tmp_path / "py_m", tmp_path / "cli_m",
                      ["mc_samples.csv", "mc_probability.csv", "mc_convergence.csv", "summary.json"])
    assert len(m["mc_samples"]["e_L"]) == 16


def test_stability(scenario_file, tmp_path):
    path = scenario_file(RUN_TOML)
    run_cli("stability", path, "--out", tmp_path / "cli", "--quiet", "--no-progress", "--speeds", "10:100:4")
    st = wheelset.stability(wheelset.Scenario(path), speeds="10:100:4")
    st.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["eigen.csv", "floquet.csv", "summary.json"])
    assert st.summary["v_cr"] > 0


def test_stability_track_model(scenario_file, tmp_path):
    # the vertical modes of the track model (docs/model.md §17) are in both summaries
    path = scenario_file(RUN_TOML + '[model]\nvertical = "track"\n')
    run_cli("stability", path, "--out", tmp_path / "cli", "--quiet", "--no-progress", "--speeds", "10:100:4")
    st = wheelset.stability(wheelset.Scenario(path), speeds="10:100:4")
    st.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["eigen.csv", "floquet.csv", "summary.json"])
    assert len(st.summary["vertical"]["modes"]) == 8


def test_wear(scenario_file, tmp_path):
    path = scenario_file(WEAR_TOML)
    run_cli("wear", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    w = wheelset.wear(wheelset.Scenario(path))
    w.save(str(tmp_path / "py"))
    files = ["wear_history.csv", "profiles.csv", "profile_snapshots.csv", "frictional_work.csv", "summary.json"]
    assert_same_files(tmp_path / "py", tmp_path / "cli", files)


def test_bifurcation(scenario_file, tmp_path):
    path = scenario_file(RUN_TOML)
    run_cli("bifurcation", path, "--out", tmp_path / "cli", "--quiet", "--no-progress", "--speeds", "20:30:5",
            "--settle", "1 s", "--window", "1 s")
    b = wheelset.bifurcation(wheelset.Scenario(path), speeds="20:30:5", settle="1 s", window="1 s")
    b.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["bifurcation.csv", "poincare.csv", "summary.json"])


def test_creep(tmp_path):
    # the CLI has no scenario for a patch: its options are the patch
    run_cli("creep", "--law", "polach", "--polach-set", "wet", "--semi-a", "8 mm", "--semi-b", "4 mm", "--load", "82 kN",
            "--xi-x", "0.002", "--phi", "0.4", "--speed", "12 m/s", "--sweep", "xi_y=-0.01:0.01:21", "--quiet",
            "--out", tmp_path / "cli")
    c = wheelset.creep(law="polach", polach_set="wet", a="8 mm", b="4 mm", N="82 kN", xi_x=0.002, phi=0.4,
                       speed="12 m/s", sweep="xi_y=-0.01:0.01:21")
    c.save(str(tmp_path / "py"))
    assert_same_files(tmp_path / "py", tmp_path / "cli", ["creep.json", "creep_curve.csv"])
    assert c.summary["settings"]["creep_law"] == "polach"
    fy = c["creep_curve"]["Fy"]
    assert len(fy) == 21 and fy[0] > 0 > fy[-1]  # the force opposes the lateral creepage (docs/model.md §13)
    with pytest.raises(ValueError, match="law: unknown creep law"):
        wheelset.creep(law="kalker")
    with pytest.raises(ValueError, match="sweep: must be"):
        wheelset.creep(sweep="xi_z=0:1:3")
