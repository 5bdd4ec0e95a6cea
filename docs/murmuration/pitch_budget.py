#!/usr/bin/env python3
"""Where a flock's climb or sink comes from: the alignment term's pitch bearing in three frames.

A probe for docs/murmuration/readings.md (stop 30), not part of the suite. It reads a run's
trajectory.csv (`flock2 run SCENE --set output.trajectory_every=20 ...`) and, for every snapshot
between T0 and T1, finds each bird's k nearest birds within R inside its field of view (the
neighbour search of the default scenes: k 7, R 10 m, 290 degrees, the 200 m box wrapped in x
and z; obstacles are not seen), takes their mean velocity, and reports the flock means of

- the pitch bearing [deg] of that velocity seen from the body axes, from the flow frame (the
  body turned about its own side axis by the angle of attack: angle of attack out, bank kept;
  the perception's "flow" frame turns the shortest way instead, which differs only under
  sideslip) and from the level frame (the direction of motion, wings level), the bearing the
  alignment term adds k_align times of to the pitch target every substep;
- the angle of attack alpha, the flight-path angle gamma and |bank| [deg] (asin of the side
  axis' vertical component), the vertical speed [m/s] and the speed [m/s].

Usage: pitch_budget.py RUN [T0 T1]   (defaults 10 30 s; needs numpy and scipy)
"""
import sys

import numpy as np
from scipy.spatial import cKDTree

K, RADIUS, FOV_DEG, BOX = 7, 10.0, 290.0, 200.0


def rotation(qw, qx, qy, qz):
    """Rotation matrices of unit quaternions: columns forward, up, side."""
    m = np.empty((len(qw), 3, 3))
    m[:, 0, 0] = 1 - 2 * (qy * qy + qz * qz)
    m[:, 0, 1] = 2 * (qx * qy - qz * qw)
    m[:, 0, 2] = 2 * (qx * qz + qy * qw)
    m[:, 1, 0] = 2 * (qx * qy + qz * qw)
    m[:, 1, 1] = 1 - 2 * (qx * qx + qz * qz)
    m[:, 1, 2] = 2 * (qy * qz - qx * qw)
    m[:, 2, 0] = 2 * (qx * qz - qy * qw)
    m[:, 2, 1] = 2 * (qy * qz + qx * qw)
    m[:, 2, 2] = 1 - 2 * (qx * qx + qy * qy)
    return m


def pitch_of(up, d):
    """Pitch [rad] of directions d in frames with these up axes (asin of the up component)."""
    n = np.linalg.norm(d, axis=1)
    return np.arcsin(np.clip((up * d).sum(1) / n, -1, 1))


def snapshot_means(s):
    pos = np.c_[s["x_m"], s["y_m"], s["z_m"]]
    vel = np.c_[s["vx_mps"], s["vy_mps"], s["vz_mps"]]
    rot = rotation(s["qw"], s["qx"], s["qy"], s["qz"])
    fwd, up, side = rot[:, :, 0], rot[:, :, 1], rot[:, :, 2]
    motion = vel / np.linalg.norm(vel, axis=1)[:, None]
    alpha = np.arctan2(-(motion * up).sum(1), (motion * fwd).sum(1))
    gamma = np.arcsin(np.clip(motion[:, 1], -1, 1))
    bank = np.arcsin(np.clip(side[:, 1], -1, 1))
    # The mean velocity of each bird's k nearest visible birds.
    wrapped = pos.copy()
    wrapped[:, [0, 2]] = np.mod(wrapped[:, [0, 2]] + BOX / 2, BOX)
    tree = cKDTree(wrapped, boxsize=[BOX, 1e9, BOX])
    dist, idx = tree.query(wrapped, k=48, distance_upper_bound=RADIUS)
    cos_half = np.cos(np.radians(FOV_DEG) / 2)
    mean = np.zeros_like(vel)
    seen = np.zeros(len(pos), bool)
    for i in range(len(pos)):
        js = idx[i][(dist[i] < np.inf) & (idx[i] != i)]
        if len(js) == 0:
            continue
        off = wrapped[js] - wrapped[i]
        off[:, [0, 2]] = np.mod(off[:, [0, 2]] + BOX / 2, BOX) - BOX / 2
        js = js[(off @ fwd[i]) >= cos_half * np.linalg.norm(off, axis=1)][:K]
        if len(js):
            mean[i], seen[i] = vel[js].mean(0), True
    # The frames: body; flow (turned by -alpha about the side axis); level along the motion.
    ca, sa = np.cos(alpha)[:, None], np.sin(alpha)[:, None]
    flow_up = sa * fwd + ca * up
    level_side = np.cross(motion, [0.0, 1.0, 0.0])
    level_side /= np.linalg.norm(level_side, axis=1)[:, None]
    level_up = np.cross(level_side, motion)
    m, k = mean[seen], seen
    return [
        np.degrees(pitch_of(up[k], m).mean()),
        np.degrees(pitch_of(flow_up[k], m).mean()),
        np.degrees(pitch_of(level_up[k], m).mean()),
        np.degrees(alpha.mean()),
        np.degrees(gamma.mean()),
        np.degrees(np.abs(bank).mean()),
        vel[:, 1].mean(),
        np.linalg.norm(vel, axis=1).mean(),
    ]


def main():
    if len(sys.argv) not in (2, 4):
        sys.exit(__doc__)
    run = sys.argv[1]
    t0, t1 = (float(sys.argv[2]), float(sys.argv[3])) if len(sys.argv) == 4 else (10.0, 30.0)
    data = np.genfromtxt(run + "/trajectory.csv", delimiter=",", names=True)
    times = [t for t in np.unique(data["time_s"]) if t0 <= t <= t1]
    if not times:
        sys.exit(f"{run}: no trajectory snapshot between {t0} and {t1} s")
    rows = np.array([snapshot_means(data[data["time_s"] == t]) for t in times])
    r = rows.mean(0)
    print(f"{run}: {len(times)} snapshots, {t0:g}-{t1:g} s")
    print(f"  alignment pitch bearing [deg]: body {r[0]:.3f}, flow {r[1]:.3f}, level {r[2]:.3f}")
    print(f"  alpha {r[3]:.2f} deg, gamma {r[4]:.2f} deg, |bank| {r[5]:.1f} deg, "
          f"vertical speed {r[6]:.3f} m/s, speed {r[7]:.2f} m/s")


if __name__ == "__main__":
    main()
