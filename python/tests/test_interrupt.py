"""Ctrl-C stops a long map: a child Python running one gets SIGINT and raises
KeyboardInterrupt within 0.5 s, and writes nothing. The latency is measured from the signal
to the moment the child's computation has returned (its `except KeyboardInterrupt`), on the
system-wide monotonic clock both processes read; the child's start-up (interpreter, import)
happens before the signal and is not part of it."""
import time

from conftest import interrupt_child

CHILD = r"""
import sys, time
import wheelset
s = wheelset.Scenario(parameters={"beta": "45 deg"})
print("ready", flush=True)
try:
    # ~1600 points of 5 s simulated each: minutes of work
    m = wheelset.map(s, speeds="10:60:40", gpe="0 mm:1 mm:40", threads=1)
    m.save(sys.argv[1])
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted %.6f" % time.monotonic(), flush=True)
"""


def test_sigint_stops_a_map_within_half_a_second(tmp_path):
    out = tmp_path / "out"

    def map_running(child):
        assert child.stdout.readline().strip() == "ready"
        time.sleep(0.5)  # the map is running

    sent, line = interrupt_child(CHILD, out, before=map_running)
    assert line and line[0] == "interrupted", line
    latency = float(line[1]) - sent
    print(f"SIGINT -> KeyboardInterrupt after {latency * 1e3:.1f} ms")
    assert 0.0 <= latency < 0.5, latency
    assert not out.exists()
