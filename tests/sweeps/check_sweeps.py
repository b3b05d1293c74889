#!/usr/bin/python3
"""The sweeps (map, tolerance, Monte Carlo, stability's parameter study) on MPI ranks and after kill -9 (docs/scaling.md).

  check_sweeps.py --wheelset BIN --workdir DIR ranks SWEEP        1, 2, 3 ranks (oversubscribed)
                                                                  give the threaded run's files byte for byte
  check_sweeps.py --wheelset BIN --workdir DIR resume SWEEP [--ranks N]
                                                                  kill -9 in the middle, then --resume:
                                                                  byte-identical files, only missing points computed
  check_sweeps.py --wheelset BIN --workdir DIR interrupt [--ranks N]
                                                                  Ctrl-C in the middle of a map: the finished points
                                                                  written, then --resume: byte-identical files
  check_sweeps.py --wheelset BIN --workdir DIR scalar SWEEP      the SIMD lanes on 1 and 2 threads give the
                                                                  scalar path's files byte for byte (and on
                                                                  1 thread its summary.json)
  check_sweeps.py --wheelset BIN --workdir DIR refuse             --resume of another scenario's, setting's or
                                                                  sweep kind's directory: one line, exit 2,
                                                                  nothing changed
  check_sweeps.py --wheelset BIN --workdir DIR too-many-ranks     under mpirun, more ranks than points and the
                                                                  bad tolerance options: one line, exit 2,
                                                                  nothing written

The files compared are the result files of the sweep; summary.json is left out, as it names
the thread count (and mpirun's rank count), which the results do not depend on.
"""
import argparse
import filecmp
import hashlib
import os
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(ROOT, "examples", "stability_gpe_map.toml")
RUNS = ["--settle", "1 s", "--window", "1 s", "-j", "1", "--quiet", "--no-progress"]
# Small sweeps (a few seconds on a loaded 2-core machine) that still hold points of
# different cost: speeds below and above v_cr, GPEs up to flange contact.
SWEEPS = {
    "map": (["map", SCENARIO, "--speeds", "60:200:6", "--gpe", "0 mm:1 mm:4", "--beta", "45 deg"],
            ["map.csv", "gpe_limit.csv"]),
    # refined (docs/model.md §24): several batches, each planned from the records before
    # on S1002 / UIC60's contact table (docs/model.md §27): the table's lanes against --scalar
    "map_profiles": (["map", os.path.join(ROOT, "tests", "sweeps", "profiles_map.toml"), "--speeds", "60:200:6",
                      "--gpe", "0 mm:1 mm:3", "--beta", "45 deg"], ["map.csv", "gpe_limit.csv"]),
    # the track model on the table (docs/model.md §27.10): its lanes against --scalar
    "map_profiles_track": (["map", os.path.join(ROOT, "tests", "sweeps", "profiles_track_map.toml"), "--speeds",
                            "60:200:6", "--gpe", "0 mm:1 mm:3", "--beta", "45 deg"], ["map.csv", "gpe_limit.csv"]),
    # Monte Carlo on the car (docs/model.md §29.11): every wheel's GPE and phase drawn, in the lanes
    "monte_carlo_car": (["tolerance", os.path.join(ROOT, "examples", "cooperrider_car.toml"), "--speeds", "60:120:2",
                         "--monte-carlo", "6", "--e-tol", "1 mm"],
                        ["mc_samples.csv", "mc_probability.csv", "mc_convergence.csv"]),
    # the tolerance search and Monte Carlo on the table (below and near the table's v_cr)
    "tolerance_profiles": (["tolerance", os.path.join(ROOT, "tests", "sweeps", "profiles_map.toml"), "--speeds",
                            "60:100:2", "--beta-points", "3", "--refine", "1", "--gpe-max", "3 mm",
                            "--gpe-resolution", "0.1 mm"], ["tolerance.csv", "tolerance_phases.csv"]),
    "monte_carlo_profiles": (["tolerance", os.path.join(ROOT, "tests", "sweeps", "profiles_map.toml"), "--speeds",
                              "60:100:2", "--monte-carlo", "12", "--e-tol", "1.5 mm"],
                             ["mc_samples.csv", "mc_probability.csv", "mc_convergence.csv"]),
    # the car (docs/model.md §29.9) below and above its v_cr (96.7 m/s): the vehicle's lanes
    "map_car": (["map", os.path.join(ROOT, "examples", "cooperrider_car.toml"), "--speeds", "60:120:3",
                 "--gpe", "0 mm:1 mm:3", "--beta", "45 deg"], ["map.csv", "gpe_limit.csv"]),
    # the tolerance over every phase of every wheel of the car (docs/model.md §29.10) in the
    # vehicle's lanes: at 60 m/s its candidates end hunting, bistable and at gpe_max; at
    # 100 m/s (above v_cr) e = 0 is bistable
    "tolerance_car": (["tolerance", os.path.join(ROOT, "examples", "cooperrider_car.toml"), "--speeds", "60:100:2",
                       "--beta-points", "2", "--gpe-max", "3 mm", "--gpe-resolution", "0.5 mm"],
                      ["vehicle_tolerance.csv", "vehicle_tolerance_candidates.csv"]),
    # the car on S1002 / UIC60's table (docs/model.md §29.17): every wheelset's table forces in
    # the vehicle's lanes; the scenario is the car's example with `geometry = "profiles"` (DERIVED)
    "map_car_profiles": (["map", "@car_profiles.toml", "--speeds", "60:120:3", "--gpe", "0 mm:1 mm:3", "--beta",
                          "45 deg"], ["map.csv", "gpe_limit.csv"]),
    "map_refined": (["map", SCENARIO, "--speeds", "60:220:17", "--gpe", "0 mm:1 mm:5", "--beta", "45 deg",
                     "--refine", "2"], ["map.csv", "gpe_limit.csv"]),
    "tolerance": (["tolerance", SCENARIO, "--speeds", "120:150:2", "--beta-points", "3", "--refine", "1",
                   "--gpe-max", "3 mm", "--gpe-resolution", "0.1 mm"], ["tolerance.csv", "tolerance_phases.csv"]),
    "monte_carlo": (["tolerance", SCENARIO, "--speeds", "120:150:2", "--monte-carlo", "12", "--e-tol", "1.5 mm"],
                    ["mc_samples.csv", "mc_probability.csv", "mc_convergence.csv"]),
    # a fleet (docs/model.md §30): the surface's search, then every row run exactly
    "fleet": (["fleet", os.path.join(ROOT, "tests", "fleet", "paper.toml"), os.path.join(ROOT, "tests", "fleet", "fleet.csv"),
               "--speeds", "110:190:5", "--beta-points", "3", "--refine", "1", "--gpe-resolution", "0.1 mm", "--exact"],
              ["fleet.csv"]),
    # the same fleet with rows decided from the surface (docs/model.md §30.3): the lanes and
    # the scalar path give the same verdicts, margins and file
    "fleet_surface": (["fleet", os.path.join(ROOT, "tests", "fleet", "paper.toml"),
                       os.path.join(ROOT, "tests", "fleet", "fleet.csv"), "--speeds", "110:190:5", "--beta-points", "3",
                       "--refine", "1", "--gpe-resolution", "0.1 mm"], ["fleet.csv"]),
    # a fleet with its life runs (docs/model.md §30.5): the surface's batches, then the life runs
    "fleet_life": (["fleet", os.path.join(ROOT, "tests", "fleet", "life.toml"), os.path.join(ROOT, "tests", "fleet", "life.csv"),
                    "--speeds", "20:30:3", "--beta-points", "3", "--refine", "0", "--gpe-resolution", "0.1 mm", "--life"],
                   ["fleet.csv"]),
    # values of different cost: the continuation of a stiffer wheelset climbs further
    "parameter_study": (["stability", SCENARIO, "--speeds", "50:250:3", "--nonlinear", "--param", "s_y=1e5:4e6:4"],
                        ["param_study.csv", "eigen.csv", "branch.csv", "summary.json"]),
}
# Scenarios written into the work directory from an example, named "@NAME" in SWEEPS: the
# example and one text replacement in it.
DERIVED = {"car_profiles.toml": (os.path.join(ROOT, "examples", "cooperrider_car.toml"),
                                 ('vehicle = "car"\n', 'vehicle = "car"\ngeometry = "profiles"\n'))}


def sweep_args(a, sweep):
    """SWEEPS[sweep]'s arguments, each derived scenario written into the work directory."""
    args = []
    for x in SWEEPS[sweep][0]:
        if x.startswith("@"):
            source, (old, new) = DERIVED[x[1:]]
            with open(source) as f:
                text = f.read()
            assert old in text, f"{source} no longer holds {old!r}"
            x = os.path.join(a.workdir, x[1:])
            with open(x, "w") as f:
                f.write(text.replace(old, new, 1))
        args.append(x)
    return args


# stability has no point-run windows (its analyses set their own); its summary.json names no
# thread or rank count, so it is compared too
RUN_OPTIONS = {"parameter_study": ["-j", "1", "--quiet", "--no-progress"]}


# Where the kill falls, as a share of the sweep's checkpointed points (default a third): the
# fleet's life runs are its last points, so its kill comes after the first of them.
KILL_AT = {"fleet_life": 0.8}


def runs_of(sweep):
    return RUN_OPTIONS.get(sweep, RUNS)
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")


def mpirun(n):
    return ["mpirun", "-q", "--oversubscribe", "-n", str(n)]


def run(cmd, expect=0):
    p = subprocess.run(cmd, capture_output=True, text=True, env=MPI_ENV, timeout=300)
    if p.returncode != expect:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}, expected {expect}\n{p.stdout}{p.stderr}")
    return p


def same_files(a, b, files):
    bad = [f for f in files if not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False)]
    if bad:
        sys.exit(f"{a} and {b} differ in {bad}")


def ranks(a, sweep):
    args, files = SWEEPS[sweep]
    threaded = os.path.join(a.workdir, "threads")
    run([a.wheelset] + args + runs_of(sweep) + ["--out", threaded])
    for n in (1, 2, 3):
        out = os.path.join(a.workdir, f"ranks{n}")
        run(mpirun(n) + [a.wheelset] + args + runs_of(sweep) + ["--out", out])
        same_files(threaded, out, files)
        print(f"{sweep}: {n} rank(s) give the threaded files byte for byte")


def scalar(a, sweep):
    args, files = sweep_args(a, sweep), SWEEPS[sweep][1]
    runs = [r for r in runs_of(sweep) if r not in ("-j", "1")]
    reference = os.path.join(a.workdir, "scalar")
    run([a.wheelset] + args + runs + ["-j", "1", "--scalar", "--out", reference])
    for threads in ("1", "2"):
        out = os.path.join(a.workdir, f"lanes{threads}")
        run([a.wheelset] + args + runs + ["-j", threads, "--out", out])
        # (a fleet's fleet_summary.json holds its wall time: fleet.csv alone is compared)
        same_files(reference, out, files + (["summary.json"] if threads == "1" and sweep.startswith(("tolerance", "monte_carlo")) else []))
        print(f"{sweep}: the lanes on {threads} thread(s) give the scalar path's files byte for byte")


def checkpoint_lines(out):
    try:
        with open(os.path.join(out, "checkpoint", "points.part"), "rb") as f:
            return f.read().count(b"\n")
    except FileNotFoundError:
        return 0


def writer_pid(launcher_pid):
    """Under mpirun, the pid of rank 0 (the writer); else the process itself."""
    for _ in range(500):
        for child in os.listdir("/proc"):
            if not child.isdigit():
                continue
            try:
                with open(f"/proc/{child}/stat") as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
                if ppid != launcher_pid:
                    continue
                with open(f"/proc/{child}/environ", "rb") as f:
                    if b"OMPI_COMM_WORLD_RANK=0\0" in f.read():
                        return int(child)
            except (OSError, ValueError, IndexError):
                continue
        time.sleep(0.01)
    sys.exit("rank 0 of mpirun not found")


def kill_in_the_middle(cmd, out, total, ranks_n, share=1 / 3):
    """Starts the sweep and kills the writer with SIGKILL once `share` of its points are checkpointed."""
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=MPI_ENV)
    victim = writer_pid(p.pid) if ranks_n else p.pid
    while checkpoint_lines(out) < max(1, int(total * share)):
        if p.poll() is not None:
            sys.exit(f"the sweep ended before it was killed ({checkpoint_lines(out)} points)")
        time.sleep(0.005)
    os.kill(victim, 9)
    p.wait(timeout=120)
    return checkpoint_lines(out)


def resume(a, sweep):
    args, files = SWEEPS[sweep]
    launcher = mpirun(a.ranks) if a.ranks else []
    full = os.path.join(a.workdir, "full")
    run([a.wheelset] + args + RUNS + ["--out", full])
    total = checkpoint_lines(full)
    out = os.path.join(a.workdir, "killed")
    kept = kill_in_the_middle(launcher + [a.wheelset] + args + RUNS + ["--out", out], out, total, a.ranks,
                              KILL_AT.get(sweep, 1 / 3))
    if kept >= total:
        sys.exit(f"the kill came too late: {kept} of {total} points were done")
    for f in files:
        if os.path.exists(os.path.join(out, f)):
            sys.exit(f"{f} exists after the kill: the sweep was not killed in the middle")
    run(launcher + [a.wheelset] + args + RUNS + ["--resume", out])
    same_files(full, out, files)
    # every point once: the resumed run computed only the missing ones (a torn last line is cut)
    if checkpoint_lines(out) != total:
        sys.exit(f"{checkpoint_lines(out)} checkpointed points after resume, {total} in the whole sweep")
    print(f"{sweep}: killed after {kept} of {total} points, resumed{' on %d ranks' % a.ranks if a.ranks else ''}: "
          "byte-identical files")


# The interrupt test's map: long enough that a signal after its first point stops it in the
# middle. mpirun does not pass SIGINT on as it is: it sends the ranks SIGTERM, measured
# 1.3 s later here (the tool treats both alike), and ends with its own exit code 1. With
# early decisions the 480-point map of an earlier version of this test had reached 430 points
# by then on an idle machine: so whole windows, and more points.
INTERRUPT_MAP = ["map", SCENARIO, "--speeds", "60:200:80", "--gpe", "0 mm:1 mm:8", "--beta", "45 deg"]
INTERRUPT_RUNS = ["--settle", "2 s", "--window", "2 s", "--no-early-decisions", "-j", "1", "--quiet", "--no-progress"]


def interrupt(a):
    """Ctrl-C (SIGINT to the process, or to mpirun) after the first point: the finished points
    written with status "interrupted", and --resume ends with the uninterrupted run's files."""
    launcher = mpirun(a.ranks) if a.ranks else []
    files = SWEEPS["map"][1]
    full = os.path.join(a.workdir, "full")
    run([a.wheelset] + INTERRUPT_MAP + INTERRUPT_RUNS + ["--out", full])
    total = checkpoint_lines(full)
    out = os.path.join(a.workdir, "interrupted")
    p = subprocess.Popen(launcher + [a.wheelset] + INTERRUPT_MAP + INTERRUPT_RUNS + ["--out", out],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=MPI_ENV)
    while checkpoint_lines(out) < 1:
        if p.poll() is not None:
            sys.exit("the sweep ended before it was interrupted")
        time.sleep(0.005)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    kept = checkpoint_lines(out)
    expected = 1 if a.ranks else 130
    if p.returncode != expected:
        sys.exit(f"interrupted sweep: exit {p.returncode}, expected {expected}\n{err}")
    if not 1 <= kept < total:
        sys.exit(f"the interrupt did not stop the sweep in the middle: {kept} of {total} points were done")
    with open(os.path.join(out, "summary.json")) as f:
        if '"status": "interrupted"' not in f.read():
            sys.exit("summary.json of the interrupted sweep does not say so")
    if f"interrupted after {kept} of {total} points" not in err:
        sys.exit(f"the interrupted sweep did not say what it kept:\n{err}")
    run(launcher + [a.wheelset] + INTERRUPT_MAP + INTERRUPT_RUNS + ["--resume", out])
    same_files(full, out, files)
    print(f"map: interrupted after {kept} of {total} points{' on %d ranks' % a.ranks if a.ranks else ''}, "
          "resumed: byte-identical files")


def digest(directory):
    h = hashlib.sha256()
    for root, _, names in sorted(os.walk(directory)):
        for n in sorted(names):
            with open(os.path.join(root, n), "rb") as f:
                h.update(n.encode() + f.read())
    return h.hexdigest()


def expect_one_line_refusal(cmd, fragment):
    p = run(cmd, expect=2)
    msg = (p.stdout + p.stderr).strip("\n")
    if msg.count("\n") != 0 or fragment not in msg:
        sys.exit(f"{' '.join(cmd)}: expected one line with '{fragment}', got:\n{msg}")


def refuse(a):
    args, _ = SWEEPS["map"]
    done = os.path.join(a.workdir, "done")
    run([a.wheelset] + args + RUNS + ["--out", done])
    before = digest(done)
    other_settings = [x if x != "45 deg" else "30 deg" for x in args]
    expect_one_line_refusal([a.wheelset] + other_settings + RUNS + ["--resume", done], "another scenario or other settings")
    # a map with early decisions (docs/model.md §20) does not continue as one without them
    expect_one_line_refusal([a.wheelset] + args + RUNS + ["--no-early-decisions", "--resume", done],
                            "another scenario or other settings")
    # nor as a refined map (docs/model.md §24)
    expect_one_line_refusal([a.wheelset] + args + RUNS + ["--refine", "1", "--resume", done],
                            "another scenario or other settings")
    other = os.path.join(a.workdir, "other.toml")
    with open(SCENARIO) as f:
        text = f.read()
    changed = text.replace('derail_limit = "30 mm"', 'derail_limit = "25 mm"')
    assert changed != text, "the example scenario no longer sets derail_limit"
    with open(other, "w") as f:
        f.write(changed)
    other_scenario = [other if x == SCENARIO else x for x in args]
    expect_one_line_refusal([a.wheelset] + other_scenario + RUNS + ["--resume", done], "another scenario or other settings")
    expect_one_line_refusal([a.wheelset] + SWEEPS["monte_carlo"][0] + RUNS + ["--resume", done], "not a monte_carlo")
    if digest(done) != before:
        sys.exit("a refused resume changed the directory")
    print("refused: resume of another setting (phase, early decisions, refinement), scenario and sweep kind")


def too_many_ranks(a):
    few = os.path.join(a.workdir, "few")
    expect_one_line_refusal(mpirun(3) + [a.wheelset, "map", SCENARIO, "--speeds", "100:120:2", "--gpe", "0 mm:0 mm:1"] +
                            RUNS + ["--out", few], "3 ranks for 2 points")
    if os.path.exists(few):
        sys.exit("more ranks than points created the output directory")
    expect_one_line_refusal(mpirun(3) + [a.wheelset, "stability", SCENARIO, "--param", "s_y=1e5:4e6:2", "--quiet",
                                         "--out", few], "3 ranks for 2 values of --param")
    if os.path.exists(few):
        sys.exit("more ranks than parameter values created the output directory")
    # the bad inputs of the threaded commands, refused on every rank with one line from rank 0
    for options, fragment in ((["--monte-carlo", "0", "--e-tol", "1 mm"], "--monte-carlo"),
                              (["--monte-carlo", "4", "--e-tol", "0 mm"], "--e-tol"),
                              (["--beta-points", "1"], "--beta-points")):
        expect_one_line_refusal(mpirun(2) + [a.wheelset, "tolerance", SCENARIO, "--speeds", "100:120:2"] + options +
                                RUNS + ["--out", few], fragment)
        if os.path.exists(few):
            sys.exit(f"{options} created the output directory")
    print("refused under mpirun: 3 ranks for 2 points or 2 parameter values, a sample count of 0, e_tol = 0, a phase grid of one point")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--wheelset", required=True)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("mode", choices=["ranks", "resume", "interrupt", "scalar", "refuse", "too-many-ranks"])
    ap.add_argument("sweep", nargs="?", choices=sorted(SWEEPS))
    ap.add_argument("--ranks", type=int, default=0)
    a = ap.parse_args()
    shutil.rmtree(a.workdir, ignore_errors=True)
    os.makedirs(a.workdir)
    if a.mode == "ranks":
        ranks(a, a.sweep)
    elif a.mode == "resume":
        resume(a, a.sweep)
    elif a.mode == "interrupt":
        interrupt(a)
    elif a.mode == "scalar":
        scalar(a, a.sweep)
    elif a.mode == "refuse":
        refuse(a)
    else:
        too_many_ranks(a)


if __name__ == "__main__":
    main()
