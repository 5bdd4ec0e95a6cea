#!/usr/bin/env bash
# How a flock answers predator strikes, from a run folder of a scene with [[predator]] entries:
#   ./tools/strike-response.sh out/predator
# For every strike (a predator entering state 2 in predators.csv) it averages the series.csv
# turning columns (mean |angular acceleration| of birds within D, D-2D and beyond 2D of the
# nearest predator) and the fraction of birds reacting over windows around the strike: 2 s
# before, then 0-1, 1-2 and 2-3 s after. A wave that spreads through the flock shows as turning
# rising first near the predator and later, less, in the outer bands.
set -euo pipefail
dir="${1:?usage: tools/strike-response.sh RUN_DIR}"
[ -f "$dir/predators.csv" ] && [ -f "$dir/series.csv" ] || {
  echo "strike-response.sh: $dir has no predators.csv and series.csv (run a scene with [[predator]])" >&2
  exit 2
}
awk -F, '
  FNR == 1 { for (i = 1; i <= NF; i++) col[FILENAME, $i] = i; next }
  FILENAME ~ /predators.csv$/ {
    p = $col[FILENAME, "predator"]; s = $col[FILENAME, "state"]
    if (s == 2 && last[p] != 2) strikes[++n] = $1
    last[p] = s; next
  }
  { t[++rows] = $1; near[rows] = $col[FILENAME, "alpha_near_radps2"]
    mid[rows] = $col[FILENAME, "alpha_mid_radps2"]; far[rows] = $col[FILENAME, "alpha_far_radps2"]
    react[rows] = $col[FILENAME, "reacting_fraction"] }
  END {
    split("-2 0 1 2", lo, " "); split("0 1 2 3", hi, " ")
    printf "%-10s %-9s %10s %10s %10s %9s\n", "strike_s", "window_s", "near", "mid", "far", "reacting"
    for (k = 1; k <= n; k++) for (w = 1; w <= 4; w++) {
      a = b = c = r = m = 0
      for (i = 1; i <= rows; i++) if (t[i] >= strikes[k] + lo[w] && t[i] < strikes[k] + hi[w]) {
        a += near[i]; b += mid[i]; c += far[i]; r += react[i]; m++ }
      if (!m) continue
      printf "%-10.2f %+d..%+d     %10.3f %10.3f %10.3f %9.3f\n", strikes[k], lo[w], hi[w], a/m, b/m, c/m, r/m
      A[w] += a/m; B[w] += b/m; C[w] += c/m; R[w] += r/m; N[w]++
    }
    for (w = 1; w <= 4; w++) if (N[w])
      printf "%-10s %+d..%+d     %10.3f %10.3f %10.3f %9.3f\n", "mean", lo[w], hi[w], A[w]/N[w], B[w]/N[w], C[w]/N[w], R[w]/N[w]
    printf "%d strikes; turning in rad/s^2\n", n
  }' "$dir/predators.csv" "$dir/series.csv"
