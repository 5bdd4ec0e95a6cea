#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite; non-zero on any failure.
# --sanitize: the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer in
# ./build-asan, where any sanitizer report fails its test.
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/setup.sh
if [ "${1:-}" = "--sanitize" ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLOCK2_SANITIZE=ON >/dev/null
  cmake --build build-asan --parallel "$(nproc)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1 \
    LSAN_OPTIONS=suppressions="$PWD/tools/lsan-suppressions.txt" \
    ctest --test-dir build-asan --output-on-failure --timeout 900 -j "$(nproc)"
  exit
fi
./tools/build.sh
ctest --test-dir build --output-on-failure --timeout 900 -j "$(nproc)"
