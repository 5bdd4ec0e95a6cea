#!/usr/bin/env bash
# Long-run check of checkpoint and restart (a benchmark-style check, not a unit test): flies a
# scene for --duration S in one go, and the same S as --pieces K pieces, each its own process
# (`flock2 run --until`, then `flock2 run --resume --until`, the last piece to the end), and
# reports whether the two give identical files (final state, series, byte for byte), the lowest
# and highest bird over the run, whether every final state is finite, and each process's peak
# resident memory (GNU time) and wall time, so memory that grows with run length shows.
#   ./tools/longrun-check.sh [--scene FILE] [--duration S] [--pieces K] [--birds N]
#                            [--threads T] [--out DIR]
# Defaults: scenes/stability-20k.toml (20,000 birds), 300 s as five 60 s pieces: about 2.2 h
# each way on 2 cores here (131 ms a step, measured 2026-12-17). The full simulated hour, for a
# machine that can run it (about 26 h each way here): --duration 3600 --pieces 60. Smaller:
# --duration 60 (about 30 min each way), or --birds 1000 --duration 20 --pieces 4.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=scenes/stability-20k.toml duration=300 pieces=5 birds="" threads=2 out=out/longrun
while [ $# -gt 0 ]; do
  case "$1" in
    --scene) scene="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --pieces) pieces="$2"; shift 2 ;;
    --birds) birds="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "longrun-check.sh: unknown option $1 (--scene, --duration, --pieces, --birds," \
         "--threads, --out)" >&2; exit 2 ;;
  esac
done
[ -x /usr/bin/time ] || { echo "longrun-check.sh: needs GNU time (apt-get install time)" >&2; exit 2; }
[ -x build/tools/flock2 ] || ./tools/build.sh >/dev/null
flock2=build/tools/flock2
sets=("simulation.duration=$duration")
[ -n "$birds" ] && sets+=("flock.0.count=$birds")
rm -rf "$out/whole" "$out/pieces"  # this tool's own folders
mkdir -p "$out"
# Runs flock2 with its arguments under GNU time; prints "peak_MB wall_s" of it. Exit 0 and 130
# (a run stopped with a checkpoint) both count as success.
timed() {
  local log=$1; shift
  local rc=0
  /usr/bin/time -f "%M %e" -o "$log.time" "$flock2" "$@" > "$log" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ]; then echo "longrun-check.sh: flock2 $* exited $rc:" >&2; tail -3 "$log" >&2; exit 1; fi
  awk '{ printf "%.0f %.0f\n", $1 / 1024, $2 }' "$log.time"
}
echo "scene $scene, ${birds:-its} birds, $duration s, $threads threads; one go, then $pieces pieces"
read -r peak wall < <(timed "$out/whole.log" run "$scene" --quiet --threads "$threads" \
  --out "$out/whole" --set "${sets[@]}")
echo "one go: peak RSS $peak MB, wall $wall s"
piece_peaks=()
for k in $(seq 1 "$pieces"); do
  until=$(awk -v d="$duration" -v k="$k" -v n="$pieces" 'BEGIN { printf "%.10g", d * k / n }')
  args=()
  [ "$k" -lt "$pieces" ] && args=(--until "$until")
  if [ "$k" -eq 1 ]; then
    read -r peak wall < <(timed "$out/piece-$k.log" run "$scene" --quiet --threads "$threads" \
      --out "$out/pieces" --set "${sets[@]}" "${args[@]}")
  else
    read -r peak wall < <(timed "$out/piece-$k.log" run --resume "$out/pieces" --quiet \
      --threads "$threads" "${args[@]}")
  fi
  piece_peaks+=("$peak")
  echo "piece $k/$pieces (to t = $until s): peak RSS $peak MB, wall $wall s"
done
status=0
for f in final_state.csv series.csv; do
  if cmp -s "$out/whole/$f" "$out/pieces/$f"; then
    echo "$f: identical ($(wc -l < "$out/whole/$f") lines)"
  else
    echo "$f: DIFFERS"; status=1
  fi
done
# Lowest and highest bird over every series row; every final state finite.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == 2 || $c["min_height_m"] < lo { lo = $c["min_height_m"] }
  NR == 2 || $c["max_height_m"] > hi { hi = $c["max_height_m"] }
  END { printf "heights: lowest bird %.2f m, highest %.2f m over the run\n", lo, hi }' \
  "$out/pieces/series.csv"
bad=$(awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.e+-]+$/) { n++; break } }
  END { print n + 0 }' "$out/pieces/final_state.csv")
echo "finite: $([ "$bad" -eq 0 ] && echo "every final state ($(($(wc -l < "$out/pieces/final_state.csv") - 1)) birds)" || echo "NO, $bad rows")"
[ "$bad" -eq 0 ] || status=1
first=${piece_peaks[0]} last=${piece_peaks[$((pieces - 1))]}
echo "memory: peak RSS per piece ${piece_peaks[*]} MB (first $first, last $last)"
ls -l "$out/pieces/checkpoint.bin" | awk '{ printf "checkpoint: %.2f MB\n", $5 / 1e6 }'
exit "$status"
