#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite; non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/setup.sh
./tools/build.sh
ctest --test-dir build --output-on-failure --timeout 900 -j "$(nproc)"
