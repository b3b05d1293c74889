"""The Python module on a bogie and a car (docs/model.md §29): run, stability, bifurcation, map,
the tolerance, wear and life write the CLI's files bit for bit for the same scenario and settings (summary.json's
wall_time_s of a run, a clock reading, left out)."""
import filecmp
import os
import time

import pytest
import wheelset
from conftest import example, interrupt_child, run_cli


def same(a, b, name):
    return filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False)


def without_wall_time(path):
    with open(path) as f:
        return [line for line in f if '"wall_time_s"' not in line]


def test_run_on_a_bogie_is_the_clis(tmp_path):
    path = example("cooperrider_bogie.toml")
    run_cli("run", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.run(wheelset.Scenario(path))
    r.save(str(tmp_path / "py"))
    assert same(tmp_path / "py", tmp_path / "cli", "timeseries.csv")
    assert without_wall_time(tmp_path / "py" / "summary.json") == without_wall_time(tmp_path / "cli" / "summary.json")
    t = r.tables["timeseries"]
    assert t["wheelset1.y"][0] == 2e-3 and t["wheelset2.y"][0] == 2e-3  # every wheelset at [initial] y
    assert t["frame1.y"][0] == 0.0
    assert r.summary["vehicle"] == "bogie"


def test_run_on_a_bogie_on_the_track_model_is_the_clis(tmp_path):
    # docs/model.md §29.16: each wheelset's vertical columns and its track model's quantities
    path = tmp_path / "bogie_track.toml"
    text = open(example("cooperrider_bogie.toml")).read()
    path.write_text(text.replace('[model]\n', '[model]\nvertical = "track"\n').replace('duration = "3 s"', 'duration = "0.2 s"'))
    run_cli("run", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.run(wheelset.Scenario(str(path)))
    r.save(str(tmp_path / "py"))
    assert same(tmp_path / "py", tmp_path / "cli", "timeseries.csv")
    assert without_wall_time(tmp_path / "py" / "summary.json") == without_wall_time(tmp_path / "cli" / "summary.json")
    t = r.tables["timeseries"]
    assert "wheelset2.z_b_R" in t and t["wheelset1.z"][0] == 0.0  # from the static equilibrium
    assert r.summary["wheelset1.max_unloading"] > 0.0


def test_stability_on_a_car_is_the_clis(tmp_path):
    path = example("cooperrider_car.toml")
    run_cli("stability", path, "--speeds", "20:120:6", "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.stability(wheelset.Scenario(path), speeds="20:120:6")
    r.save(str(tmp_path / "py"))
    for name in ("eigen.csv", "summary.json"):
        assert same(tmp_path / "py", tmp_path / "cli", name), name
    # 42 states: 42 eigenvalues per speed
    assert len(r.tables["eigen"]["speed"]) == 6 * 42


def balanced(path, out):
    # the example with every wheel balanced, so that the ramp gives v_lim (docs/model.md §29.13)
    with open(path) as f:
        lines = [line[:3] + " = 0\n" if line.startswith(("e_L =", "e_R =")) else line for line in f]
    out.write_text("".join(lines))
    return str(out)


def test_bifurcation_on_a_balanced_bogie_is_the_clis(tmp_path):
    # docs/model.md §29.13: the sweeps up and down, the linear v_cr and the ramp's v_lim, as
    # `wheelset bifurcation` writes them, byte for byte
    path = balanced(example("cooperrider_bogie.toml"), tmp_path / "bogie.toml")
    run_cli("bifurcation", path, "--speeds", "90:110:10", "--settle", "1 s", "--window", "1 s",
            "--out", tmp_path / "cli", "--quiet")
    r = wheelset.bifurcation(wheelset.Scenario(path), speeds="90:110:10", settle="1 s", window="1 s")
    r.save(str(tmp_path / "py"))
    assert sorted(os.listdir(tmp_path / "py")) == ["summary.json", "vehicle_bifurcation.csv"]
    for name in ("vehicle_bifurcation.csv", "summary.json"):
        assert same(tmp_path / "py", tmp_path / "cli", name), name
    t = r.tables["vehicle_bifurcation"]
    assert len(t["speed"]) == 6  # 3 speeds, up and down
    # the worst wheel's amplitude is the larger wheelset's (§29.9)
    assert list(t["max_abs_y"]) == [max(a, b) for a, b in zip(t["wheelset1.max_y"], t["wheelset2.max_y"])]
    assert r.summary["vehicle"] == "bogie"
    assert r.summary["nonlinear"]["found"]
    assert r.summary["nonlinear"]["v_lim"] <= r.summary["linear"]["v_cr"] + 0.02


def test_bifurcation_on_a_car_with_gpe_is_the_clis(tmp_path):
    # with GPE the sweeps run and the ramp is left out (§29.13); one direction, --no-branch as branch=False
    path = example("cooperrider_car.toml")
    run_cli("bifurcation", path, "--speeds", "80:100:20", "--settle", "0.5 s", "--window", "0.5 s",
            "--direction", "down", "--no-branch", "--out", tmp_path / "cli", "--quiet")
    r = wheelset.bifurcation(wheelset.Scenario(path), speeds="80:100:20", settle="0.5 s", window="0.5 s",
                             direction="down", branch=False)
    r.save(str(tmp_path / "py"))
    for name in ("vehicle_bifurcation.csv", "summary.json"):
        assert same(tmp_path / "py", tmp_path / "cli", name), name
    t = r.tables["vehicle_bifurcation"]
    assert list(t["speed"]) == [100.0, 80.0]
    assert "body.max_phi" in t and "wheelset4.hunting" in t
    assert "nonlinear" not in r.summary


BOGIE_IRREGULAR_TOML = """[scenario]
name = "bogie-irregular"
[model]
vehicle = "bogie"
[run]
speed = "30 m/s"
duration = "3 s"
[output]
interval = "2 ms"
[track]
irregularity = "erri_low"
seed = 5
realisation = 2
length = "1 km"
"""


def test_run_on_a_bogie_on_an_irregular_track_is_the_clis_with_each_wheelsets_track_statistics(tmp_path):
    # docs/model.md §29.12: irregularity.csv and summary.json's track object as the CLI's, each
    # wheelset's statistics (§28.6) against NumPy's on its own columns of timeseries.csv (as
    # tests/reference/irregularity_ref.py checks one wheelset's: 1e-9 relative), and the top
    # level the largest over the wheelsets.
    import numpy as np
    path = tmp_path / "bogie.toml"
    path.write_text(BOGIE_IRREGULAR_TOML)
    run_cli("run", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.run(wheelset.Scenario(str(path)))
    r.save(str(tmp_path / "py"))
    assert same(tmp_path / "py", tmp_path / "cli", "timeseries.csv")
    assert same(tmp_path / "py", tmp_path / "cli", "irregularity.csv")
    assert same(tmp_path / "py", tmp_path / "cli", "irregularity_psd.csv")
    assert without_wall_time(tmp_path / "py" / "summary.json") == without_wall_time(tmp_path / "cli" / "summary.json")
    track = r.summary["track"]
    ts = r.tables["timeseries"]
    dt = ts["t"][1] - ts["t"][0]
    w = max(1, int(round(2.0 / (30.0 * dt))))
    assert track["sliding_window_samples"] == w

    def sliding(values):
        return np.convolve(values, np.ones(w) / w, mode="valid")

    checked = 0
    for key, unit, column, filt in [("YQ_L_2m", "", "YQ_L", True), ("YQ_R_2m", "", "YQ_R", True),
                                    ("SumY_2m", "_N", "SumY", True), ("YQ_L", "", "YQ_L", False),
                                    ("YQ_R", "", "YQ_R", False), ("SumY", "_N", "SumY", False),
                                    ("Q_L", "_N", "N_L", False), ("Q_R", "_N", "N_R", False)]:
        for suffix, stat in (("_max", np.max), ("_p99_85", lambda a: np.percentile(a, 99.85))):
            name = key + suffix + unit
            per = []
            for k in (1, 2):
                values = np.asarray(ts[f"wheelset{k}.{column}"])
                ref = stat(np.abs(sliding(values) if filt else values))
                got = track[f"wheelset{k}"][name]
                assert abs(got - ref) <= 1e-9 * max(abs(ref), 1e-12), (k, name, got, ref)
                per.append(got)
                checked += 1
            assert track[name] == max(per), name
    assert checked == 32
    # the two wheelsets meet the track 2 a_b apart: their statistics differ
    assert track["wheelset1"]["Q_R_max_N"] != track["wheelset2"]["Q_R_max_N"]


# A bogie's wear to a low OOR limit in a few coarse steps (as tests/unit/test_vehicle_life.cpp):
# the trailing wheelset a quarter turn on, so the wheelsets wear apart.
BOGIE_WEAR_TOML = """[model]
vehicle = "bogie"
[parameters]
e_L = "0.5 mm"
e_R = "0.5 mm"
beta = "40 deg"
[wheelset2]
e_L = "0.5 mm"
e_R = "0.5 mm"
beta = "40 deg"
sigma_L = "90 deg"
[run]
speed = "25 m/s"
[initial]
y = "1 mm"
[wear]
distance = "100000 km"
max_depth_per_step = "8 um"
limit_oor = "12 um"
n_rev = 2
settle_revolutions = 20
resettle_revolutions = 5
"""


def bogie_wear_scenario(tmp_path):
    path = tmp_path / "bogie_wear.toml"
    path.write_text(BOGIE_WEAR_TOML)
    return str(path)


def test_wear_on_a_bogie_is_the_clis(tmp_path):
    # wheelset.wear on a bogie (docs/model.md §29.14): in memory (save) and into a directory,
    # the files of `wheelset wear` byte for byte
    path = bogie_wear_scenario(tmp_path)
    run_cli("wear", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    files = ["summary.json", "vehicle_frictional_work.csv", "vehicle_profiles.csv", "vehicle_wear_history.csv"]
    # a run into a directory keeps its checkpoint there (docs/wear.md §5a); save() writes none
    assert sorted(os.listdir(tmp_path / "cli")) == ["checkpoint"] + files
    r = wheelset.wear(wheelset.Scenario(path))
    r.save(str(tmp_path / "py"))
    d = wheelset.wear(wheelset.Scenario(path), out=str(tmp_path / "py_dir"))
    for out in ("py", "py_dir"):
        assert sorted(os.listdir(tmp_path / out)) == (files if out == "py" else ["checkpoint"] + files), out
        for name in files:
            assert same(tmp_path / out, tmp_path / "cli", name), (out, name)
    assert r.summary["vehicle"] == "bogie" and r.summary["end"] == "reprofiling_limit_oor"
    assert d.summary["limit_wheelset"] == r.summary["limit_wheelset"] >= 1
    h = r.tables["vehicle_wear_history"]
    assert len(h["step"]) == r.summary["steps"] + 1  # the start and every step
    assert h["wheelset2.oor_pp_R"][0] == 0.0 and h["wheelset2.oor_pp_R"][-1] > 0.0


# wheelset.wear(s, out=DIR) on a bogie, stopped by Ctrl-C after some wear steps; every step is
# checkpointed ("0 s"), and ~9 steps of 1.5 um outlast the signal sent once the first is.
STOPPED_WEAR = r"""
import sys
import wheelset
try:
    wheelset.wear(wheelset.Scenario(sys.argv[1]), out=sys.argv[2])
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def checkpoint_step(directory):
    # the checkpoint's "step N" and "finished 0|1" lines (results/vehicle_wear_checkpoint.cpp)
    with open(os.path.join(directory, "checkpoint", "vehicle_state.txt")) as f:
        lines = dict(line.split(" ", 1) for line in f.read().splitlines()[:7] if " " in line)
    return int(lines["step"]), lines["finished"] == "1"


def test_wear_on_a_bogie_stopped_and_resumed_is_the_clis(tmp_path):
    # docs/wear.md §5a: Python's run into a directory, interrupted and continued with
    # wear(resume=dir), ends with the uninterrupted CLI run's files byte for byte
    path = tmp_path / "bogie_wear.toml"
    path.write_text(BOGIE_WEAR_TOML.replace('"8 um"', '"1.5 um"').replace("n_rev = 2", "n_rev = 10")
                    + 'checkpoint_interval = "0 s"\n')
    path = str(path)
    run_cli("wear", path, "--out", tmp_path / "cli", "--quiet", "--no-progress")
    steps, finished = checkpoint_step(tmp_path / "cli")
    assert finished and steps >= 6, steps  # long enough for the stop to fall inside it
    parts = str(tmp_path / "parts")

    def first_step_checkpointed(child):
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and child.poll() is None:
            if os.path.exists(os.path.join(parts, "checkpoint", "vehicle_state.txt")) and checkpoint_step(parts)[0] >= 1:
                return
            time.sleep(0.005)

    _, line = interrupt_child(STOPPED_WEAR, path, parts, before=first_step_checkpointed)
    assert line == ["interrupted"], line
    stopped, finished = checkpoint_step(parts)
    print(f"stopped after wear step {stopped} of {steps}")
    assert not finished and 1 <= stopped < steps, (stopped, steps)
    with pytest.raises(ValueError, match="holds an unfinished wear run"):  # a fresh run would overwrite it
        wheelset.wear(wheelset.Scenario(path), out=parts)
    r = wheelset.wear(resume=parts)
    assert checkpoint_step(parts) == (steps, True)
    files = ["summary.json", "vehicle_frictional_work.csv", "vehicle_profiles.csv", "vehicle_wear_history.csv"]
    for name in files:
        assert same(parts, tmp_path / "cli", name), name
    assert r.summary["steps"] == steps and r.summary["vehicle"] == "bogie"


def test_life_on_a_bogie_is_the_clis(tmp_path):
    # wheelset.life on a bogie (docs/model.md §29.15): life.csv (with limit_wheelset) and
    # summary.json of `wheelset life`, byte for byte
    path = bogie_wear_scenario(tmp_path)
    grid = {"gpe": "0.5 mm:0.5 mm:1", "beta": "0 deg:90 deg:2"}
    run_cli("life", path, "--gpe", grid["gpe"], "--beta", grid["beta"], "-j", "2", "--out", tmp_path / "cli",
            "--quiet", "--no-progress")
    r = wheelset.life(wheelset.Scenario(path), threads=2, **grid)
    r.save(str(tmp_path / "py"))
    for name in ("life.csv", "summary.json"):
        assert same(tmp_path / "py", tmp_path / "cli", name), name
    t = r.tables["life"]
    assert min(t["limit_wheelset"]) >= 1  # every point ended at a wheel's limit
    assert r.summary["vehicle"] == "bogie"


def test_tolerance_on_a_bogie_is_the_clis(tmp_path):
    # wheelset.tolerance on a bogie (docs/model.md §29.10): the search over every phase of every
    # wheel, vehicle_tolerance.csv, its candidates and summary.json of `wheelset tolerance`, byte
    # for byte; 60 m/s has a tolerance, 120 m/s (above the example's v_cr, 97 m/s) none
    path = example("cooperrider_bogie.toml")
    run_cli("tolerance", path, "--speeds", "60:120:2", "--beta-points", "3", "--gpe-max", "3 mm",
            "--gpe-resolution", "0.1 mm", "--settle", "1 s", "--window", "1 s", "-j", "2", "--out", tmp_path / "cli",
            "--quiet", "--no-progress")
    r = wheelset.tolerance(wheelset.Scenario(path), speeds=[60, 120], gpe_max="3 mm", gpe_resolution="0.1 mm",
                           beta_points=3, settle="1 s", window="1 s", threads=2)
    r.save(str(tmp_path / "py"))
    for name in ("vehicle_tolerance.csv", "vehicle_tolerance_candidates.csv", "summary.json"):
        assert same(tmp_path / "py", tmp_path / "cli", name), name
    t = r.tables["vehicle_tolerance"]
    assert list(t["any_admissible"]) == [1.0, 0.0]
    assert 0 < t["e_tol"][0] < 3e-3 and t["e_tol"][1] == 0.0
    # the tolerance is the smallest candidate's limit at its speed (§29.10)
    c = r.tables["vehicle_tolerance_candidates"]
    assert t["e_tol"][0] == min(e for v, e in zip(c["speed"], c["e_lim"]) if v == 60)
    assert r.summary["vehicle"] == "bogie" and r.summary["speeds"][0]["e_tol"] == t["e_tol"][0]
