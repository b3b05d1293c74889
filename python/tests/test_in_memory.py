"""Results reach Python from the result objects, not from files: every entry point's arrays and
summary equal, bit for bit, what its saved files give when read back (by Python's csv and json
modules, not by the module's own reader), and no entry point creates a temporary directory.
The numbers of the files are the shortest text that reads back as the same double
(io/number_format.hpp), so exact equality is what the files promise."""
import csv
import json
import math
import os
import struct
import subprocess
import sys

import numpy as np
import pytest

import wheelset
from conftest import WEAR_TOML, example

RUN_TOML = """[scenario]
name = "in-memory"
[parameters]
e_L = "0.2 mm"
e_R = "0.2 mm"
beta = "45 deg"
[initial]
y = "1 mm"
[run]
speed = "25 m/s"
duration = "0.3 s"
"""



def bits(x):
    """A double's bit pattern; every NaN as one (the file writes each as "nan")."""
    return "nan" if math.isnan(x) else struct.pack("<d", x)


def read_csv_file(path):
    """(header, rows of cell texts), comment lines skipped."""
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    rows = list(csv.reader(lines))
    return rows[0], rows[1:]


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def assert_table_equals_file(table, path):
    header, rows = read_csv_file(path)
    assert list(table) == header, path
    for k, name in enumerate(header):
        cells = [row[k] for row in rows]
        values = table[name]
        assert len(values) == len(cells), (path, name)
        if all(is_number(c) for c in cells):  # how the file's reader decides too (csv.hpp)
            assert values.dtype == np.float64, (path, name)
            assert [bits(v) for v in values] == [bits(float(c)) for c in cells], (path, name)
        else:
            assert list(values) == cells, (path, name)


def assert_same_json(a, b, where="summary"):
    """Equal values of the same types, floats to the bit (json.load's NaN-free view)."""
    assert type(a) is type(b), (where, a, b)
    if isinstance(a, dict):
        assert list(a) == list(b), where
        for key in a:
            assert_same_json(a[key], b[key], f"{where}.{key}")
    elif isinstance(a, list):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_json(x, y, f"{where}[{i}]")
    elif isinstance(a, float):
        assert bits(a) == bits(b), (where, a, b)
    else:
        assert a == b, where


def assert_result_equals_saved(result, directory):
    result.save(str(directory))
    assert sorted(os.listdir(directory)) == result.files
    stems = [name[:-4] for name in result.files if name.endswith(".csv")]
    assert list(result.tables) == stems  # in the files' order, as before (to_pandas() takes the first)
    for stem in stems:
        assert_table_equals_file(result[stem], directory / f"{stem}.csv")
    summary_file = "creep.json" if result.command == "creep" else "summary.json"
    with open(directory / summary_file) as f:
        assert_same_json(result.summary, json.load(f))


@pytest.fixture
def scenario(tmp_path):
    path = tmp_path / "scenario.toml"
    path.write_text(RUN_TOML)
    return wheelset.Scenario(str(path))


def test_run(scenario, tmp_path):
    r = wheelset.run(scenario)
    r.save(str(tmp_path / "run"))
    header, rows = read_csv_file(tmp_path / "run" / "timeseries.csv")
    assert r.columns == header and len(r) == len(rows) > 100
    for k, name in enumerate(header):
        assert [bits(v) for v in r[name]] == [bits(float(row[k])) for row in rows], name
    with open(tmp_path / "run" / "summary.json") as f:
        assert_same_json(r.summary, json.load(f))


def test_map_refined(scenario, tmp_path):
    # refined (docs/model.md §24): the inferred points' numbers are nan in the file and here
    m = wheelset.map(scenario, speeds="150:200:5", gpe="0 mm:1 mm:5", beta="45 deg", settle="2 s",
                     window="0.5 s", threads=2, refine=2)
    assert 0 < sum(m["map"]["inferred"]) < 25 and np.isnan(m["map"]["max_abs_y"]).any()
    assert_result_equals_saved(m, tmp_path / "map")


def test_stability_nonlinear(scenario, tmp_path):
    # e = 0 for the branch of the hunting cycle (v_lim), then with the scenario's GPE (floquet.csv)
    centred = scenario.replace(parameters={"e_L": 0.0, "e_R": 0.0})
    st = wheelset.stability(centred, speeds="10:100:4", nonlinear=True)
    assert "branch" in st.tables
    assert_result_equals_saved(st, tmp_path / "nonlinear")
    st = wheelset.stability(scenario, speeds="10:100:4")
    assert "floquet" in st.tables
    assert_result_equals_saved(st, tmp_path / "gpe")


def test_bifurcation(scenario, tmp_path):
    b = wheelset.bifurcation(scenario.replace(parameters={"e_L": 0.0, "e_R": 0.0}), speeds="20:30:5",
                             settle="1 s", window="1 s")
    assert set(b.tables) == {"bifurcation", "poincare", "branch"}
    assert_result_equals_saved(b, tmp_path / "centred")
    b = wheelset.bifurcation(scenario, speeds="20:30:5", settle="1 s", window="1 s")
    assert_result_equals_saved(b, tmp_path / "forced")


def test_tolerance_and_monte_carlo(scenario, tmp_path):
    runs = dict(settle="0.5 s", window="0.5 s", threads=2)
    t = wheelset.tolerance(scenario, speeds="100:150:2", beta_points=3, refine=1, gpe_max="3 mm", **runs)
    assert_result_equals_saved(t, tmp_path / "tolerance")
    m = wheelset.monte_carlo(scenario, speeds="100:150:2", samples=8, e_tol="1.5 mm", **runs)
    assert_result_equals_saved(m, tmp_path / "monte_carlo")


def test_creep(tmp_path):
    c = wheelset.creep(law="polach", polach_set="wet", a="8 mm", b="4 mm", N="82 kN", xi_x=0.002, phi=0.4,
                       speed="12 m/s", sweep="xi_y=-0.01:0.01:21")
    assert_result_equals_saved(c, tmp_path / "sweep")
    assert_result_equals_saved(wheelset.creep(), tmp_path / "point")  # creep.json alone


def test_life(tmp_path):
    life = wheelset.life(wheelset.Scenario(example("life_egg_small.toml")), gpe="0.3 mm:0.4 mm:2",
                         beta="90 deg:180 deg:2", threads=2)
    assert_result_equals_saved(life, tmp_path / "life")


def test_wear(tmp_path):
    # in memory (no out) and in a directory that checkpoints (out): the same tables and files
    path = tmp_path / "wear.toml"
    path.write_text(WEAR_TOML)
    w = wheelset.wear(wheelset.Scenario(str(path)))
    assert len(w["wear_history"]["step"]) > 1
    assert_result_equals_saved(w, tmp_path / "wear")
    d = wheelset.wear(wheelset.Scenario(str(path)), out=str(tmp_path / "job"))
    assert "checkpoint" in os.listdir(tmp_path / "job")
    d.save(str(tmp_path / "job_saved"))
    assert d.files == w.files
    for name in w.files:
        assert (tmp_path / "job_saved" / name).read_bytes() == (tmp_path / "wear" / name).read_bytes(), name


NO_TEMPORARY_FILES = """
import os, sys, wheelset
s = wheelset.Scenario(sys.argv[1])
runs = dict(settle="0.5 s", window="0.5 s", threads=2)
results = [
    wheelset.map(s, speeds="20:30:2", gpe="0 mm:0.4 mm:2", **runs),
    wheelset.stability(s, speeds="10:100:4"),
    wheelset.bifurcation(s, speeds="20:30:5", settle="0.5 s", window="0.5 s"),
    wheelset.tolerance(s, speeds="100:150:2", beta_points=3, refine=1, gpe_max="3 mm", **runs),
    wheelset.monte_carlo(s, speeds="100:150:2", samples=4, e_tol="1.5 mm", **runs),
    wheelset.creep(sweep="xi_y=0:0.01:5"),
    wheelset.life(wheelset.Scenario(sys.argv[2]), gpe=["0.3 mm"], beta=["90 deg"], threads=1),
    wheelset.wear(wheelset.Scenario(sys.argv[3])),
]
for r in results:
    assert r.tables is not None and r.summary
r = wheelset.run(s)
assert len(r.y) > 0 and r.summary["samples"] == len(r)
print(sorted(os.listdir(os.environ["TMPDIR"])))  # while the results are alive
"""


def test_no_temporary_directory(scenario, tmp_path):
    # a private TMPDIR: the computations, their tables and summaries leave nothing in it
    empty = tmp_path / "tmp"
    empty.mkdir()
    path = tmp_path / "scenario.toml"
    wear_path = tmp_path / "wear.toml"
    wear_path.write_text(WEAR_TOML)
    env = dict(os.environ, TMPDIR=str(empty))
    p = subprocess.run([sys.executable, "-c", NO_TEMPORARY_FILES, str(path), example("life_egg_small.toml"), str(wear_path)],
                       env=env, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "[]"
    assert os.listdir(empty) == []
