#!/usr/bin/env bash
# A run into a folder an earlier run used removes that run's files (a stale trajectory.csv, old
# frames, an old analysis) and nothing else; it ends with a line saying what to look at next.
# Usage: check_out_folder.sh FLOCK2 SCENE OUTDIR
set -u
flock2=$1 scene=$2 out=$3
rm -rf "$out"
# The earlier run: 100 birds with a trajectory, and an analysis folder and frames beside it.
"$flock2" run "$scene" --quiet --out "$out" --set flock.0.count=100 simulation.duration=0.2 \
  simulation.settle_time=0.1 output.trajectory_every=10 > /dev/null 2>&1 || { echo "FAIL: first run"; exit 1; }
[ -s "$out/trajectory.csv" ] || { echo "FAIL: no trajectory from the first run"; exit 1; }
mkdir -p "$out/analysis" "$out/frames"
echo "old" > "$out/analysis/field.md"
echo "old" > "$out/frames/frame_00001.png"
echo "mine" > "$out/notes.txt"
# The new run: 50 birds, no trajectory.
"$flock2" run "$scene" --quiet --out "$out" --set flock.0.count=50 simulation.duration=0.2 \
  simulation.settle_time=0.1 > "$out.log" 2>&1 || { echo "FAIL: second run"; cat "$out.log"; exit 1; }
grep -q "removed [0-9]* files of an earlier run from $out" "$out.log" || { echo "FAIL: no notice"; cat "$out.log"; exit 1; }
for stale in trajectory.csv analysis frames; do
  [ ! -e "$out/$stale" ] || { echo "FAIL: stale $stale left"; exit 1; }
done
[ "$(cat "$out/notes.txt")" = mine ] || { echo "FAIL: a user's file was touched"; exit 1; }
[ "$(sed -n 2p "$out/final_state.csv" | cut -d, -f1)" = 0 ] || { echo "FAIL: final_state"; exit 1; }
[ "$(($(wc -l < "$out/final_state.csv") - 1))" -eq 50 ] || { echo "FAIL: final_state is not the new run's"; exit 1; }
grep -q "^next: open $out/series.png" "$out.log" || { echo "FAIL: no next line"; cat "$out.log"; exit 1; }
[ -s "$out/series.png" ] || { echo "FAIL: no series.png"; exit 1; }
echo "out folder holds one run"
