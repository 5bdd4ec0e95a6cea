#!/usr/bin/env bash
# Installs what is needed, builds, and runs the main demo: three birds through scripted turns,
# then the quick scene (1,000 birds, 20 s) with its outputs, frames and video in out/quick/, and a
# still of its end with the boundary-term birds in orange in out/quick-still/.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/setup.sh
./tools/build.sh
./build/tools/flock2 demo --duration 10 --every 1
./build/tools/flock2 render scenes/quick.toml --out out/quick "$@"
./build/tools/flock2 render scenes/quick.toml --frame 20 --colour boundary --out out/quick-still \
  --quiet "$@" >/dev/null
echo "demo: video out/quick/video.mp4 (frames in out/quick/frames/), still out/quick-still/still.png"
