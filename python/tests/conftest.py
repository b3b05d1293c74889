"""Shared helpers of the Python module's tests: the CLI binary and the source tree (both from
the environment CTest sets, python/tests/CMakeLists.txt), and running the CLI."""
import os
import signal
import subprocess
import sys
import time

import pytest

SOURCE_DIR = os.environ.get("WHEELSET_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("WHEELSET_BINARY", os.path.join(SOURCE_DIR, "build", "wheelset"))


def example(name):
    return os.path.join(SOURCE_DIR, "examples", name)


def run_cli(*args, check=True):
    """Runs `wheelset ARGS`; returns the CompletedProcess (stdout and stderr as text)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, errors="replace", timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"wheelset {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def interrupt_child(script, *args, before=lambda child: None):
    """Starts `python -c script ARGS` (this environment, stdout a pipe), calls before(child) (it
    waits until the child's work is under way), sends SIGINT and returns (the monotonic time it
    was sent, the child's next stdout line split); the child must exit 0 within 60 s, and is
    killed if it does not."""
    child = subprocess.Popen([sys.executable, "-c", script, *map(str, args)], stdout=subprocess.PIPE, text=True,
                             env=dict(os.environ))
    try:
        before(child)
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        line = child.stdout.readline().split()
        assert child.wait(timeout=60) == 0
    finally:
        if child.poll() is None:
            child.kill()
    return sent, line


@pytest.fixture
def short_run_scenario():
    """The paper's Fig. 8 case (GPE 0.2 mm, beta 45 deg, flange contact) for 0.3 s: long
    enough to reach flange contact, short enough for a test."""
    import wheelset
    return wheelset.Scenario(example("paper_v25_e02_beta45.toml"), run={"duration": "0.3 s"})


# ~7 wear steps of 20 revolutions from out-of-round wheels (as tests/unit/test_wear_resume.cpp),
# shared by test_same_as_cli.py and test_in_memory.py
WEAR_TOML = """[parameters]
e_L = "0.4 mm"
e_R = "0.4 mm"
beta = "180 deg"
[integrator]
rtol = 1e-9
atol = 1e-13
[wear]
distance = "40 km"
max_depth_per_step = "0.003 um"
n_rev = 20
output_interval = "10 km"
harmonics_L = "2: 5 um"
"""
