"""1,000 runs in a loop do not grow the resident memory by more than 5 %: a result's arrays,
the C++ vectors under them and its scenario are all freed with it."""
import gc

import wheelset


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_thousand_runs_do_not_grow_rss():
    # 101 samples x 24 columns: a leaked result would be 19 kB a run, 19 MB over the loop
    s = wheelset.Scenario(run={"duration": "0.1 s"}, initial={"y": "1 mm"})
    for _ in range(50):  # warm-up: allocator pools, imports, lazily created types
        r = wheelset.run(s)
        _ = r.y, r.summary
    gc.collect()
    before = rss_bytes()
    for _ in range(1000):
        r = wheelset.run(s)
        _ = r.y, r.summary, r["N_L"]
    del r
    gc.collect()
    after = rss_bytes()
    assert after < 1.05 * before, (before, after)


def test_thousand_file_results_do_not_grow_rss():
    # a creep curve of 501 rows x 8 columns: its tables (the arrays own the C++ vectors they
    # took over) and summary dict; a leaked result would be >= 32 kB a call, 32 MB over the loop
    for _ in range(50):
        c = wheelset.creep(sweep="xi_y=0:0.01:501")
        _ = c["creep_curve"]["Fy"], c.summary
    gc.collect()
    before = rss_bytes()
    for _ in range(1000):
        c = wheelset.creep(sweep="xi_y=0:0.01:501")
        _ = c["creep_curve"]["Fy"], c.summary, c.tables
    del c
    gc.collect()
    after = rss_bytes()
    assert after < 1.05 * before, (before, after)
