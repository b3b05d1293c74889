"""The Python module on a bogie and a car (docs/model.md §29): run, stability, map and the
tolerance write the CLI's files bit for bit for the same scenario and settings (summary.json's
wall_time_s of a run, a clock reading, left out)."""
import filecmp
import os

import wheelset
from conftest import example, run_cli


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


def test_stability_on_a_car_is_the_clis(tmp_path):
    path = example("cooperrider_car.toml")
    run_cli("stability", path, "--speeds", "20:120:6", "--out", tmp_path / "cli", "--quiet", "--no-progress")
    r = wheelset.stability(wheelset.Scenario(path), speeds="20:120:6")
    r.save(str(tmp_path / "py"))
    for name in ("eigen.csv", "summary.json"):
        assert same(tmp_path / "py", tmp_path / "cli", name), name
    # 42 states: 42 eigenvalues per speed
    assert len(r.tables["eigen"]["speed"]) == 6 * 42


def test_bifurcation_refuses_a_vehicle():
    # docs/model.md §29.13: the vehicle's bifurcation runs on the command line only; the
    # single wheelset's sweep on a car's scenario would answer another question.
    import pytest
    with pytest.raises(ValueError, match="model.vehicle"):
        wheelset.bifurcation(wheelset.Scenario(example("cooperrider_car.toml")), speeds="20:30:10")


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
