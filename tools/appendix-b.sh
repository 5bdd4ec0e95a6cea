#!/usr/bin/env bash
# The four sensitivity sweeps of the paper's Appendix B on scenes/sweep-base.toml: flock size,
# field of view, boundary size B and reaction time k_r. Each is resumable (rerun to finish an
# interrupted sweep). Results: out/appendix-b/<sweep>/sweep.csv and sweep_*.png.
#   tools/appendix-b.sh [--paper] [more flock2 sweep arguments, e.g. --repeat 3 or --jobs 4]
# --paper: at the paper's size, 5,000 birds for 40 s (dt stays 5 ms: at the paper's 10 ms the
# attitude servo is refused as unstable), into out/appendix-b-paper/<sweep>.
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/appendix-b sets=()
if [ "${1:-}" = "--paper" ]; then
  out=out/appendix-b-paper sets=(flock.0.count=5000 simulation.duration=40)
  shift
fi
./tools/setup.sh
./tools/build.sh
f=./build/tools/flock2
s=scenes/sweep-base.toml
# The flock-size sweep varies the count itself, so it takes only the duration.
$f sweep $s --vary flock.0.count=1000:5000:1000 --jobs 2 --out $out/birds \
  ${sets[@]+--set "${sets[@]:1}"} "$@"
$f sweep $s --vary social.fov=90:360:30 --jobs 2 --out $out/fov ${sets[@]+--set "${sets[@]}"} "$@"
$f sweep $s --vary social.boundary_size=0:40:5 --jobs 2 --out $out/boundary \
  ${sets[@]+--set "${sets[@]}"} "$@"
$f sweep $s --vary flight.reaction_time=0.05:0.5:0.05 --jobs 2 --out $out/reaction \
  ${sets[@]+--set "${sets[@]}"} "$@"
