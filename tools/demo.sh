#!/usr/bin/env bash
# Installs what is needed, builds, and runs the main demo.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/setup.sh
./tools/build.sh
./build/tools/flock2 demo "$@"
