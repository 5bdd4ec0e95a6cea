#!/usr/bin/env python3
"""At what scale a flock's order is lost, and the numbers of its alignment diffusion.

A probe for docs/murmuration/readings.md (stop 31), not part of the suite. It reads a run's
trajectory.csv (`flock2 run SCENE --set output.trajectory_every=N ...`) and, for every snapshot
between T0 and T1 a multiple of EVERY seconds from T0, prints

- P_all: the polarization |mean of v_i/|v_i|| of every bird;
- P7, P50, P500: the mean over birds of the polarization of the bird with its k nearest birds
  (k = 7, 50, 500; 3-D distance, the 200 m box wrapped in x and z): 1 when every neighbourhood
  of that size is aligned, however the headings differ across the flock;
- turn: how fast the mean heading turns between snapshots [deg/s];
- border, inner: the mean angle [deg] of a bird's heading to the mean heading, for birds with
  fewer (border) or at least (inner) the median count of birds within R = 10 m;
- ell2: <r^2>/6 [m^2] over each bird's 7 nearest birds inside a cone of FOV degrees (290, the
  default scenes') about its velocity (the perception looks about the body's forward axis and
  within R = 10 m, which this probe does not; a bird with fewer than 7 such among its 40 nearest
  is left out): the length^2 of the alignment term's Laplacian in the continuum limit, were the
  neighbours isotropic (the blind cone makes them not, hence the next column);
- fwd: the mean over birds of the forward component [m] of the mean offset to those 7
  neighbours (the rear blind cone makes it positive), the length of the limit's gradient
  (advection) term: the mean of psi_j - psi_i is about fwd . grad psi + ell2 Laplacian psi.

Usage: order_probe.py RUN [T0 T1 EVERY [FOV]]   (defaults 20 60 2 s, 290 degrees; numpy, scipy)
"""
import sys

import numpy as np
from scipy.spatial import cKDTree

BOX, K_VIEW, RADIUS, FOV_DEG = 200.0, 7, 10.0, 290.0  # m, birds, m, degrees


def snapshots(path, wanted):
    """Yields (time, positions, velocities) for the snapshots whose time `wanted` accepts."""
    keep, rows, current = {}, [], None
    with open(path) as f:
        header = next(f).strip().split(',')
        ti, xi, vi = header.index('time_s'), header.index('x_m'), header.index('vx_mps')
        for line in f:
            fields = line.split(',')
            stamp = fields[ti]
            if stamp != current:
                if rows:
                    a = np.array(rows)
                    yield float(current), a[:, 0:3], a[:, 3:6]
                rows, current = [], stamp
            if keep.setdefault(stamp, wanted(float(stamp))):
                rows.append([float(c) for c in fields[xi:xi + 3] + fields[vi:vi + 3]])
    if rows:
        a = np.array(rows)
        yield float(current), a[:, 0:3], a[:, 3:6]


def wrapped(d):
    """Nearest-image offsets in the wrapped x and z."""
    d = d.copy()
    d[..., 0] -= BOX * np.round(d[..., 0] / BOX)
    d[..., 2] -= BOX * np.round(d[..., 2] / BOX)
    return d


def main():
    run = sys.argv[1]
    if len(sys.argv) not in (2, 5, 6):
        sys.exit(__doc__)
    t0, t1, every = (float(a) for a in sys.argv[2:5]) if len(sys.argv) > 4 else (20.0, 60.0, 2.0)
    fov = float(sys.argv[5]) if len(sys.argv) > 5 else FOV_DEG

    def wanted(t):
        k = (t - t0) / every
        return t0 - 1e-9 <= t <= t1 + 1e-9 and abs(k - round(k)) < 1e-6

    cos_view = np.cos(np.radians(fov / 2))
    print("    t  P_all    P7   P50  P500  turn  border  inner   ell2    fwd")
    previous = None
    for t, x, v in snapshots(run + '/trajectory.csv', wanted):
        x = x.copy()
        x[:, 0] %= BOX
        x[:, 2] %= BOX
        u = v / np.linalg.norm(v, axis=1)[:, None]
        tree = cKDTree(x, boxsize=[BOX, 1e9, BOX])
        local = []
        for k in (7, 50, 500):
            _, idx = tree.query(x, k=k + 1)
            local.append(np.linalg.norm(u[idx].mean(axis=1), axis=1).mean())
        mean = u.mean(axis=0)
        p_all = np.linalg.norm(mean)
        mean /= p_all
        off_mean = np.degrees(np.arccos(np.clip(u @ mean, -1, 1)))
        count = np.array([len(c) for c in tree.query_ball_point(x, RADIUS)]) - 1
        border = count < np.median(count)
        turn = np.nan if previous is None else np.degrees(
            np.arccos(np.clip(previous @ mean, -1, 1))) / every
        previous = mean
        # The 7 nearest inside the field of view, from the 40 nearest.
        dist, idx = tree.query(x, k=41)
        off = wrapped(x[idx[:, 1:]] - x[:, None, :])
        along = np.einsum('ijk,ik->ij', off, u)
        seen = along >= cos_view * dist[:, 1:]
        rank = np.cumsum(seen, axis=1)
        chosen = seen & (rank <= K_VIEW)
        full = chosen.sum(axis=1) == K_VIEW
        r2 = (np.where(chosen, dist[:, 1:] ** 2, 0).sum(axis=1) / K_VIEW)[full]
        fwd = (np.where(chosen, along, 0).sum(axis=1) / K_VIEW)[full]
        print(f"{t:5.1f} {p_all:6.3f} {local[0]:5.3f} {local[1]:5.3f} {local[2]:5.3f} "
              f"{turn:5.2f} {off_mean[border].mean():7.1f} {off_mean[~border].mean():6.1f} "
              f"{r2.mean() / 6:6.3f} {fwd.mean():6.3f}")


if __name__ == '__main__':
    main()
