#!/usr/bin/env python3
"""The bank bands' size and growth along the flight, from a kymograph (stop 32).

A probe for docs/murmuration/readings.md, not part of the suite. It reads the kymograph.csv
that `flock2 analyze RUN --kymograph-axis velocity` wrote (bins along the flight, +position
the direction of flight) and prints, over the bins holding at least MIN birds:

- per bin: its position [m], its birds, the s.d. over time of its mean bank angle [deg], and
  the same less the mean over bins at each time (the flock-wide turning taken out: the bands'
  own amplitude; rising toward the back means they grow as they travel);
- the bands' spectrum: the share of the mean over bins of |FFT|^2 of each bin's bank, less the
  mean over bins at that time (the flock-wide turning) and its own mean, in bands of frequency
  (Hann window, the whole series);
- the spatial autocorrelation of the bank profile along the flight, averaged over time: its
  first zero [m] is a quarter wavelength for a sine, so four times it estimates the bands'
  wavelength (two bands, one of each sign).

The bins kept must be one unbroken run (a thinly filled bin inside the flock is refused, as
are fewer than three bins and a kymograph without bank angles).

Usage: band_probe.py RUN [MIN]   (MIN default 20 birds; numpy)
"""
import sys
from pathlib import Path

import numpy as np


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__.strip().splitlines()[-1])
    path = Path(argv[1]) / "analysis" / "kymograph.csv"
    minimum = int(argv[2]) if len(argv) == 3 else 20
    data = np.genfromtxt(path, delimiter=",", names=True)
    times = np.unique(data["time_s"])
    positions = np.unique(data["position_m"])
    T, B = len(times), len(positions)
    if T * B != len(data) or np.any(data["time_s"] != np.repeat(times, B)) or np.any(
            data["position_m"] != np.tile(positions, T)):
        sys.exit(f"band_probe.py: {path}: not {T} times x {B} bins, time-major, bins ascending")
    bank = data["bank_deg"].reshape(T, B)
    birds = data["birds"].reshape(T, B)[0]
    keep = np.nonzero(birds >= minimum)[0]
    if len(keep) < 3 or keep[-1] - keep[0] + 1 != len(keep):
        sys.exit(f"band_probe.py: {path}: the bins with >= {minimum} birds ({list(keep)}) are not "
                 "one run of three or more; lower MIN")
    x, bank = positions[keep], bank[:, keep]
    if not np.all(np.isfinite(bank)):
        sys.exit(f"band_probe.py: {path}: no bank angles (a trajectory without attitude?)")
    print(f"{path}: {T} samples over {times[0]:g}-{times[-1]:g} s, {len(keep)} of {B} bins "
          f"with >= {minimum} birds")
    # The profile along the flight less its mean over bins: the flock-wide turning taken out.
    profile = bank - bank.mean(axis=1, keepdims=True)
    print("bin position [m] (+ = front), birds, bank s.d. [deg], less the flock-wide turning")
    for p, n, sd, band in zip(x, birds[keep], bank.std(axis=0), profile.std(axis=0)):
        print(f"  {p:8.1f} {int(n):6d} {sd:7.2f} {band:7.2f}")
    step = (times[-1] - times[0]) / (T - 1)
    z = profile - profile.mean(axis=0)
    power = (np.abs(np.fft.rfft(z * np.hanning(T)[:, None], axis=0)) ** 2).mean(axis=1)
    freq = np.fft.rfftfreq(T, step)
    edges = [0.0, 0.2, 0.5, 1.0, 2.0, 5.0, np.inf]
    shares = [power[(freq > lo) & (freq <= hi)].sum() / power[1:].sum()
              for lo, hi in zip(edges[:-1], edges[1:])]
    print("bands' power by frequency: " + ", ".join(
        f"{lo:g}-{hi:g} Hz {100 * s:.0f} %" for lo, hi, s in zip(edges[:-1], edges[1:], shares)))
    width = x[1] - x[0]
    corr = []
    for lag in range(len(x) // 2 + 1):
        a, b = profile[:, : len(x) - lag], profile[:, lag:]
        corr.append((a * b).mean() / np.sqrt((a * a).mean() * (b * b).mean()))
    corr = np.array(corr)
    print("spatial autocorrelation: " + " ".join(f"{c:.2f}" for c in corr))
    below = np.nonzero(corr <= 0)[0]
    if len(below):
        k = below[0]
        zero = width * (k - 1 + corr[k - 1] / (corr[k - 1] - corr[k]))
        print(f"first zero {zero:.1f} m: wavelength about {4 * zero:.0f} m")
    else:
        print("no zero within half the flock")


if __name__ == "__main__":
    main(sys.argv)
