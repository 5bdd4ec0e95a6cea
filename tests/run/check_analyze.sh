#!/usr/bin/env bash
# flock2 analyze end to end: a short run with a trajectory and in-run observables, then the
# analysis of it (tables, CSVs and figures), the same rows from the trajectory as the run wrote,
# and the table from observables.csv alone when there is no trajectory.
# Usage: check_analyze.sh FLOCK2 SCENE OUTDIR
set -u
flock2=$1 scene=$2 out=$3
rm -rf "$out" "$out-notraj"
"$flock2" run "$scene" --quiet --out "$out" --threads 1 --set flock.0.count=300 \
  flock.0.radius=6 simulation.duration=4 simulation.settle_time=1 output.trajectory_every=10 \
  output.observables=true output.observables_interval=1 > "$out.run" 2>&1 \
  || { echo "FAIL: run"; cat "$out.run"; exit 1; }
"$flock2" analyze "$out" --quiet --min-turn 0 > "$out.analyze" 2>&1 \
  || { echo "FAIL: analyze"; cat "$out.analyze"; exit 1; }
a="$out/analysis"
for f in field.md observables.csv correlation.csv correlation_lengths.csv r1_histogram.csv cluster_events.csv \
         propagation.csv kymograph.csv correlation.png xi_vs_L.png r1_histogram.png \
         kymograph.png propagation.png; do
  [ -s "$a/$f" ] || { echo "FAIL: missing $a/$f"; cat "$out.analyze"; exit 1; }
done
grep -q "| polarization | 0.96" "$a/field.md" || { echo "FAIL: table"; cat "$a/field.md"; exit 1; }
# 4 snapshots (1..4 s) both ways, 300 birds in each propagation row set.
[ "$(wc -l < "$a/observables.csv")" -eq 5 ] || { echo "FAIL: analyze rows"; exit 1; }
[ "$(wc -l < "$out/observables.csv")" -eq 5 ] || { echo "FAIL: run rows"; exit 1; }
# same_rows LABEL A B: the rows of two observables.csv agree to 1e-6 relative (a trajectory keeps
# 10 significant digits), nan where both are nan.
same_rows() {
  paste -d, "$2" "$3" | awk -F, -v label="$1" 'NR > 1 {
    n = NF / 2
    for (k = 1; k <= n; ++k) {
      x = $k; y = $(k + n)
      if (x == "nan" && y == "nan") continue
      d = x - y; if (d < 0) d = -d
      s = x < 0 ? -x : x; if (s < 1) s = 1
      if (d > 1e-6 * s) { print "FAIL: " label "column " k " row " NR ": " x " vs " y; bad = 1 }
    }
  } END { exit bad }'
}
# The run's rows and the rows measured from the trajectory agree.
same_rows "" "$out/observables.csv" "$a/observables.csv" || exit 1
# The same run with an H5MD trajectory: analyze reads trajectory.h5 and measures the same rows.
h5="$out-h5md"
rm -rf "$h5"
"$flock2" run "$scene" --quiet --out "$h5" --threads 1 --set flock.0.count=300 \
  flock.0.radius=6 simulation.duration=4 simulation.settle_time=1 output.trajectory_every=10 \
  output.observables=true output.observables_interval=1 output.trajectory_format='"h5md"' \
  > "$h5.run" 2>&1 || { echo "FAIL: h5md run"; cat "$h5.run"; exit 1; }
[ -s "$h5/trajectory.h5" ] && [ ! -e "$h5/trajectory.csv" ] || { echo "FAIL: no trajectory.h5"; ls "$h5"; exit 1; }
"$flock2" analyze "$h5" --quiet --min-turn 0 > "$h5.analyze" 2>&1 \
  || { echo "FAIL: analyze h5md"; cat "$h5.analyze"; exit 1; }
for f in field.md observables.csv correlation.csv kymograph.csv propagation.csv; do
  [ -s "$h5/analysis/$f" ] || { echo "FAIL: missing $h5/analysis/$f"; cat "$h5.analyze"; exit 1; }
done
same_rows "h5md " "$out/observables.csv" "$h5/analysis/observables.csv" || exit 1
# A trajectory whose third snapshot repeats the second's time is refused, naming the line.
bad="$out-badtime"
rm -rf "$bad" && mkdir -p "$bad"
cp "$out/scene.toml" "$bad/"
awk -F, -v OFS=, 'NR == 1 { print; next }
  $1 != last { last = $1; ++k; if (k == 2) t2 = $2; if (k == 3) { line = NR } }
  k == 3 { $2 = t2 } { print } END { print line > "/dev/stderr" }' \
  "$out/trajectory.csv" > "$bad/trajectory.csv" 2> "$bad.line"
"$flock2" analyze "$bad" --quiet > "$bad.analyze" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL: repeated time: exit $rc"; cat "$bad.analyze"; exit 1; }
grep -q "trajectory.csv:$(cat "$bad.line"): the snapshot at t = .* s does not follow the one before it" \
  "$bad.analyze" || { echo "FAIL: repeated time message"; cat "$bad.analyze"; exit 1; }
# Without a trajectory the run's observables.csv makes the table.
mkdir -p "$out-notraj"
cp "$out/scene.toml" "$out/observables.csv" "$out/final_state.csv" "$out-notraj/"
"$flock2" analyze "$out-notraj" > "$out.notraj" 2>&1 || { echo "FAIL: analyze without trajectory"; cat "$out.notraj"; exit 1; }
grep -q "rows of the run's observables.csv" "$out-notraj/analysis/field.md" \
  || { echo "FAIL: table from observables.csv"; cat "$out.notraj"; exit 1; }
echo "analyze outputs complete"
