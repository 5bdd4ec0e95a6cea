#!/usr/bin/env bash
# Runs one libFuzzer harness for a given time.
#   ./tools/fuzz.sh scene SECONDS [libFuzzer options...]
# Harnesses: scene (the scene loader; seed corpus: scenes/*.toml), mesh (the mesh loader; input:
# one format byte, 0 OBJ 1 STL 2 PLY 3 glTF 4 GLB 5 FBX (mod 6), then the file; seed corpus:
# meshes/*.obj and tests/fuzz/regressions/mesh/*). Builds with clang in ./build-fuzz (ASan + UBSan + coverage). The growing
# corpus is kept in ./fuzz-work/HARNESS/corpus (not in git); crashes and hangs land in
# ./fuzz-work/HARNESS/ as crash-* / timeout-* files: fix them and copy the input into
# tests/fuzz/regressions/HARNESS/, which the test suite replays.
set -euo pipefail
cd "$(dirname "$0")/.."
harness="${1:?usage: tools/fuzz.sh scene|mesh SECONDS [libFuzzer options]}"
seconds="${2:?usage: tools/fuzz.sh scene|mesh SECONDS [libFuzzer options]}"
shift 2
case "$harness" in
  scene) seeds=(scenes tests/fuzz/regressions/scene) ;;
  mesh) seeds=(meshes tests/fuzz/regressions/mesh) ;;
  *) echo "fuzz.sh: unknown harness '$harness' (scene or mesh)" >&2; exit 2 ;;
esac
./tools/setup.sh
FLOCK2_EXTRA_PACKAGES="clang libomp-dev" ./tools/setup.sh
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DFLOCK2_FUZZ=ON -DFLOCK2_BUILD_TESTS=OFF -DFLOCK2_BUILD_TOOLS=OFF >/dev/null
cmake --build build-fuzz --target "${harness}_loader_fuzz"
work="fuzz-work/$harness"
mkdir -p "$work/corpus"
for d in "${seeds[@]}"; do
  [ -d "$d" ] || continue
  for f in "$d"/*; do
    [ -f "$f" ] && [ "${f##*.}" != md ] || continue
    dest="$work/corpus/seed-$(basename "$f")"
    [ -e "$dest" ] && continue
    if [ "$harness" = mesh ] && [ "$d" = meshes ]; then
      { printf '\x00'; cat "$f"; } >"$dest"  # format byte 0 = OBJ, then the file
    else
      cp "$f" "$dest"
    fi
  done
done
echo "fuzz: $harness for $seconds s; corpus $work/corpus; findings in $work/"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions="$PWD/tools/lsan-suppressions.txt" \
  "./build-fuzz/tests/fuzz/${harness}_loader_fuzz" -max_total_time="$seconds" -timeout=10 -max_len=8192 \
  -rss_limit_mb=4096 -artifact_prefix="$work/" -print_final_stats=1 "$@" "$work/corpus"
