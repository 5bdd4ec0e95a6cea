#!/usr/bin/env bash
# Long-run stability check (a benchmark-style check, not a unit test): runs
# scenes/stability-20k.toml (20,000 birds, one hour simulated) and scenes/stability-extreme.toml
# (fov 360, B 0, k_avoid 10x, dt 10 ms) and reports, for each, whether the run finished with every
# state finite (flock2 stops with exit code 1 and names the bird otherwise) and how far the birds
# went: lowest and highest bird over the run against the ground and the ceiling.
#   ./tools/stability.sh [--duration S] [--birds N] [--out DIR]
# --duration and --birds shorten the runs (the full ones take about 11-14 h and 1.4 h on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
duration="" birds="" out="out/stability"
# Both scenes' [world]: ground at y = 0 m, ceiling at y = 150 m.
ground=0 ceiling=150
while [ $# -gt 0 ]; do
  case "$1" in
    --duration) duration="$2"; shift 2 ;;
    --birds) birds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "stability.sh: unknown option $1 (--duration S, --birds N, --out DIR)" >&2; exit 2 ;;
  esac
done
./tools/build.sh >/dev/null
mkdir -p "$out"
status=0
for name in stability-20k stability-extreme; do
  sets=()
  [ -n "$duration" ] && sets+=("simulation.duration=$duration")
  [ -n "$birds" ] && sets+=("flock.0.count=$birds")
  dir="$out/$name"
  rm -rf "$dir"  # this tool's own output folder: no stale series from an earlier run
  start=$(date +%s)
  rc=0
  ./build/tools/flock2 run "scenes/$name.toml" --out "$dir" --quiet ${sets[@]:+--set "${sets[@]}"} \
    >"$out-$name.log" 2>&1 || rc=$?
  wall=$(( $(date +%s) - start ))
  if [ ! -f "$dir/series.csv" ]; then
    echo "$name: exit $rc before any output:"; tail -3 "$out-$name.log"; status=1; continue
  fi
  # Lowest and highest bird over every series row; the last simulated time reached.
  read -r t_end low high < <(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { t = $1; lo = (NR == 2 || $c["min_height_m"] < lo) ? $c["min_height_m"] : lo;
      hi = (NR == 2 || $c["max_height_m"] > hi) ? $c["max_height_m"] : hi }
    END { print t, lo, hi }' "$dir/series.csv")
  inside=$(awk -v lo="$low" -v hi="$high" -v g="$ground" -v c="$ceiling" \
    'BEGIN { print (lo >= g && hi <= c) ? "yes" : "no" }')
  finished=no; [ "$rc" -eq 0 ] && [ -f "$dir/summary.csv" ] && finished=yes
  echo "$name: exit $rc, finished $finished, simulated ${t_end} s in ${wall} s wall;" \
       "lowest bird ${low} m (ground $ground), highest ${high} m (ceiling $ceiling), inside the world: $inside"
  # Lowest, mean and highest bird against time, with the ground and the ceiling.
  gnuplot -e "set terminal pngcairo size 900,420; set output '$out/$name-heights.png';
    set datafile separator ','; set key autotitle columnhead outside right;
    set title '$name: bird heights over the run'; set xlabel 'simulated time [s]';
    set ylabel 'height [m]'; set yrange [-5:155];
    plot '$dir/series.csv' using 1:'min_height_m' with lines title 'lowest',
         '' using 1:'mean_height_m' with lines title 'mean',
         '' using 1:'max_height_m' with lines title 'highest',
         $ground with lines dashtype 2 lc 'black' title 'ground',
         $ceiling with lines dashtype 2 lc 'black' title 'ceiling'" \
    && echo "$name: plot $out/$name-heights.png" || echo "$name: gnuplot could not draw the plot"
  [ "$finished" = yes ] && [ "$inside" = yes ] || status=1
  [ "$rc" -eq 0 ] || tail -3 "$out-$name.log"
done
exit $status
