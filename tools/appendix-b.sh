#!/usr/bin/env bash
# The four sensitivity sweeps of the paper's Appendix B on scenes/sweep-base.toml: flock size,
# field of view, boundary size B and reaction time k_r. Each is resumable (rerun to finish an
# interrupted sweep). Results: out/appendix-b/<sweep>/sweep.csv and sweep_*.png.
# Extra arguments go to every sweep, e.g. --repeat 3 or --jobs 4.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/setup.sh
./tools/build.sh
f=./build/tools/flock2
s=scenes/sweep-base.toml
$f sweep $s --vary flock.0.count=1000:5000:1000 --jobs 2 --out out/appendix-b/birds "$@"
$f sweep $s --vary social.fov=90:360:30 --jobs 2 --out out/appendix-b/fov "$@"
$f sweep $s --vary social.boundary_size=0:40:5 --jobs 2 --out out/appendix-b/boundary "$@"
$f sweep $s --vary flight.reaction_time=0.05:0.5:0.05 --jobs 2 --out out/appendix-b/reaction "$@"
