#!/usr/bin/env python3
"""Reference outputs of the zero-lag Butterworth low-pass, computed by scipy.signal.filtfilt.

Writes crates/copzmp/tests/data/lowpass/scipy_filtfilt.csv: for each case (order per pass, cut-off,
sample rate, signal), the input signal x and scipy's output y, one row per sample. The design
follows copzmp::algorithms::lowpass (Winter's cut-off correction for the double pass):

    C  = (2**(1/2) - 1) ** (1 / (2 * order))
    fd = fs / pi * arctan(tan(pi * fc / fs) / C)          # corrected single-pass cut-off
    b, a = butter(order, 2 * fd / fs)
    y = filtfilt(b, a, x)                                  # defaults: padtype="odd", padlen=3*max(len(a), len(b))

The Rust test crates/copzmp/tests/lowpass.rs reads this file and needs no Python; the Python test
crates/copzmp-py/tests/test_lowpass.py runs scipy itself when it is installed.

Usage: python3 tools/scipy_lowpass_reference.py   (pip install scipy numpy)
"""
import pathlib

import numpy as np
import scipy
from scipy.signal import butter, filtfilt

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "crates" / "copzmp" / "tests" / "data" / "lowpass" / "scipy_filtfilt.csv"


def design(order, fc, fs):
    c = (2.0 ** 0.5 - 1.0) ** (1.0 / (2 * order))
    fd = fs / np.pi * np.arctan(np.tan(np.pi * fc / fs) / c)
    return butter(order, 2 * fd / fs)


def signal(rng, n, fs):
    t = np.arange(n) / fs
    # A force-plate-like bump (stance), a slow drift, a 2 Hz sway and white noise.
    stance = np.where((t > 0.2 * t[-1]) & (t < 0.7 * t[-1]), 700.0 * np.sin(np.pi * (t - 0.2 * t[-1]) / (0.5 * t[-1])) ** 2, 0.0)
    return 25.0 + 3.0 * t + 40.0 * np.sin(2 * np.pi * 2.0 * t) + stance + rng.normal(0.0, 8.0, n)


def main():
    rng = np.random.default_rng(20261216)
    cases = [(2, 6.0, 100.0, 160), (2, 20.0, 1000.0, 400), (1, 10.0, 200.0, 120), (3, 15.0, 500.0, 250), (4, 8.0, 120.0, 200)]
    lines = [
        f"# scipy {scipy.__version__}, numpy {np.__version__}: filtfilt(butter(order, 2*fd/fs), x), fd Winter-corrected",
        "# made by: python3 tools/scipy_lowpass_reference.py",
        "case,order,cutoff_hz,rate_hz,k,x,y",
    ]
    for i, (order, fc, fs, n) in enumerate(cases):
        x = signal(rng, n, fs)
        b, a = design(order, fc, fs)
        y = filtfilt(b, a, x)
        for k in range(n):
            lines.append(f"{i},{order},{fc!r},{fs!r},{k},{float(x[k])!r},{float(y[k])!r}")
    OUT.write_text("\n".join(lines) + "\n")
    print(f"wrote {OUT} ({len(lines)} lines)")


if __name__ == "__main__":
    main()
