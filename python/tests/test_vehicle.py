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
