#!/usr/bin/env bash
# Installs what is needed, builds, and runs the main demo: three birds through scripted turns,
# then the quick scene (1,000 birds, 20 s) with its outputs in out/quick/.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/setup.sh
./tools/build.sh
./build/tools/flock2 demo --duration 10 --every 1
./build/tools/flock2 run scenes/quick.toml --out out/quick "$@"
