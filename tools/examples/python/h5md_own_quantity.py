#!/usr/bin/env python3
"""Reads an H5MD trajectory with h5py and computes a quantity of our own: for every frame, the
flock's radius of gyration and the mean angle between each bird's body forward axis and its
velocity (how far the bodies point off their paths).

    PYTHONPATH=build/python python3 tools/examples/python/h5md_own_quantity.py --out out/h5md

Runs scenes/quick.toml for 2 s with output.trajectory_format = "h5md" first (flock2.run), then
reads out/h5md/trajectory.h5 with h5py alone and writes own_quantity.csv beside it.
"""

import argparse
import pathlib

import h5py
import numpy as np

import flock2

ROOT = pathlib.Path(__file__).resolve().parents[3]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="out/h5md", help="the run's folder")
parser.add_argument("--threads", type=int, default=None, help="OpenMP threads (default: all)")
args = parser.parse_args()
out = pathlib.Path(args.out)

files = flock2.run(ROOT / "scenes/quick.toml", out=out, threads=args.threads,
                   set={"simulation.duration": 2.0, "simulation.settle_time": 1.0,
                        "output.trajectory_every": 20, "output.trajectory_format": "h5md"})


def forward_axes(q):
    """Body forward axes q (1, 0, 0) q* of unit quaternions (..., 4), w x y z."""
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)], axis=-1)


with h5py.File(files["trajectory.h5"], "r") as f:
    birds = f["particles/birds"]
    time = birds["position/time"][()]  # (F,) seconds
    position = birds["position/value"][()]  # (F, N, 3) metres
    velocity = birds["velocity/value"][()]  # (F, N, 3) m/s
    orientation = birds["orientation/value"][()]  # (F, N, 4) w x y z
    unit = birds["position/value"].attrs["unit"]
    periodic = [b.decode() == "periodic" for b in birds["box"].attrs["boundary"]]
    edges = birds["box/edges"][()]

# The flock stays well inside one periodic image in 2 s, so no unwrapping is needed here; for a
# flock across the seam, take displacements modulo the box edges on the periodic axes.
centroid = position.mean(axis=1, keepdims=True)
gyration = np.sqrt(((position - centroid) ** 2).sum(axis=2).mean(axis=1))
forward = forward_axes(orientation)
heading = velocity / np.linalg.norm(velocity, axis=2, keepdims=True)
off_path = np.degrees(np.arccos(np.clip((forward * heading).sum(axis=2), -1, 1))).mean(axis=1)

table = out / "own_quantity.csv"
with open(table, "w") as csv:
    csv.write(f"time_s,radius_of_gyration_{unit},mean_body_to_velocity_deg\n")
    for row in zip(time, gyration, off_path):
        csv.write("%.3f,%.4f,%.4f\n" % row)
print(f"h5md: {position.shape[0]} frames of {position.shape[1]} birds (box {edges} m, periodic "
      f"{periodic}); radius of gyration {gyration[0]:.1f} -> {gyration[-1]:.1f} {unit}, "
      f"bodies {off_path[-1]:.1f} deg off their paths; wrote {table}")
