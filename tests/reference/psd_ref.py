#!/usr/bin/python3
"""scipy.signal.welch on samples written by a C++ test (tests/unit/test_psd.cpp).

    /usr/bin/python3 psd_ref.py --samples IN.txt --fs FS --nperseg N [--noverlap K] [--nfft M] --out OUT.txt

IN.txt: one sample per line (%.17g).  OUT.txt: one line per frequency bin, "f density"
(%.17g).  Everything else is scipy's default (periodic Hann window, constant detrend,
one-sided, density scaling, mean average), which is what docs/model.md §10 asks for.
"""
import argparse
import sys
import warnings

import numpy as np
from scipy.signal import welch


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", required=True)
    ap.add_argument("--fs", type=float, required=True)
    ap.add_argument("--nperseg", type=int, required=True)
    ap.add_argument("--noverlap", type=int, default=None)
    ap.add_argument("--nfft", type=int, default=None)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    x = np.loadtxt(a.samples, dtype=float, ndmin=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "nperseg is greater than input length"
        f, p = welch(x, fs=a.fs, nperseg=a.nperseg, noverlap=a.noverlap, nfft=a.nfft)
    with open(a.out, "w") as fh:
        for fi, pi in zip(f, p):
            fh.write("%.17g %.17g\n" % (fi, pi))
    return 0


if __name__ == "__main__":
    sys.exit(main())
