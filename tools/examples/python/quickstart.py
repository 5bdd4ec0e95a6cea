#!/usr/bin/env python3
"""Quickstart: load scenes/quick.toml, fly it for 5 s, plot polarization against time and a 3-D
scatter of the flock to PNG.

    PYTHONPATH=build/python python3 tools/examples/python/quickstart.py --out out/quickstart

(after `cmake --install`, plain python3 finds flock2). Writes polarization.png and flock.png.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # PNG files, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import flock2  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="out/quickstart", help="folder for the PNGs")
parser.add_argument("--seconds", type=float, default=5.0, help="simulated time [s]")
parser.add_argument("--threads", type=int, default=None, help="OpenMP threads (default: all)")
args = parser.parse_args()
out = pathlib.Path(args.out)
out.mkdir(parents=True, exist_ok=True)

scene = flock2.load_scene(ROOT / "scenes/quick.toml")
sim = flock2.Simulation(scene, threads=args.threads)  # records nothing: we measure ourselves
times, polarization = [], []
every = round(0.1 / sim.dt)  # a sample every 0.1 s
while sim.time < args.seconds - 1e-9:
    sim.step(every)  # the GIL is released while it flies
    m = sim.metrics()  # the series.csv row of the state now
    times.append(m["time_s"])
    polarization.append(m["polarization"])

fig, ax = plt.subplots(figsize=(6, 3.5))
ax.plot(times, polarization, lw=2)
ax.set_xlabel("time [s]")
ax.set_ylabel("polarization")
ax.set_ylim(0, 1.05)
ax.set_title(f"{sim.bird_count} birds, scenes/quick.toml")
fig.tight_layout()
fig.savefig(out / "polarization.png", dpi=100)

p = sim.positions  # (N, 3) metres, y up; a read-only view valid until the next step
boundary = sim.boundary_flags  # the birds the boundary term acted on
fig = plt.figure(figsize=(6, 5))
ax = fig.add_subplot(projection="3d")
ax.scatter(p[~boundary, 0], p[~boundary, 2], p[~boundary, 1], s=2, c="#1f77b4", label="inside")
ax.scatter(p[boundary, 0], p[boundary, 2], p[boundary, 1], s=2, c="#ff7f0e", label="boundary")
ax.set_xlabel("x [m]")
ax.set_ylabel("z [m]")
ax.set_zlabel("height [m]")
ax.legend(loc="upper left")
ax.set_title(f"t = {sim.time:.1f} s")
fig.tight_layout()
fig.savefig(out / "flock.png", dpi=100)
print(f"quickstart: {sim.bird_count} birds for {sim.time:.1f} s, polarization "
      f"{polarization[-1]:.3f}; wrote {out / 'polarization.png'} and {out / 'flock.png'}")
