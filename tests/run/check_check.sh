#!/usr/bin/env bash
# flock2 check: a valid scene prints the resolved scene, the files a run writes and a wall-time
# estimate, and runs nothing; a bad one is exit 2 naming the problem; --frame 0 renders the
# spawn. Usage: check_check.sh FLOCK2 SCENE OUTDIR
set -u
flock2=$1 scene=$2 out=$3
rm -rf "$out" "$out-spawn"
"$flock2" check "$scene" --out "$out" --threads 2 --set output.trajectory_every=20 > "$out.log" 2>&1 \
  || { echo "FAIL: check of a valid scene"; cat "$out.log"; exit 1; }
grep -q '^\[simulation\]' "$out.log" || { echo "FAIL: no resolved scene"; exit 1; }
grep -q '^#   --set output.trajectory_every=20' "$out.log" || { echo "FAIL: the --set is not in the header"; exit 1; }
grep -q "^check: $scene is valid: 1,000 birds, 20 s at dt 0.005 s = 4,000 steps" "$out.log" || { echo "FAIL: summary"; cat "$out.log"; exit 1; }
grep -q "^writes: $out/{scene.toml, series.csv, series.png, summary.csv, final_state.csv, trajectory.csv}" "$out.log" || { echo "FAIL: file list"; cat "$out.log"; exit 1; }
grep -q "^trajectory.csv: about 38 MB (201 frames of 1,000 birds)" "$out.log" || { echo "FAIL: trajectory size"; cat "$out.log"; exit 1; }
grep -q "^estimate: about [0-9]* s .* at 2 threads, from [0-9,]* bird-steps/s measured at 1,000 birds, 2 threads" "$out.log" || { echo "FAIL: estimate"; cat "$out.log"; exit 1; }
[ ! -e "$out" ] || { echo "FAIL: check wrote the run folder"; exit 1; }
# A bad scene: every problem, exit code 2.
"$flock2" check "$scene" --set social.fov=400 social.boundry=1 > "$out.bad" 2>&1
[ $? -eq 2 ] || { echo "FAIL: exit code of a bad scene"; exit 1; }
grep -q "fov: expected a number in \[0.0, 360.0\] degrees, got 400" "$out.bad" || { echo "FAIL: range message"; cat "$out.bad"; exit 1; }
grep -q 'did you mean "boundary"' "$out.bad" || { echo "FAIL: suggestion"; exit 1; }
grep -q "is not valid (2 problems)" "$out.bad" || { echo "FAIL: count"; cat "$out.bad"; exit 1; }
# A benchmark file without figures for the model: no estimate, said so.
echo "date,cpu" > "$out.csv"
"$flock2" check "$scene" --quiet --benchmarks "$out.csv" > "$out.none" 2>&1 || { echo "FAIL: check without figures"; exit 1; }
grep -q "^estimate: none" "$out.none" || { echo "FAIL: no-estimate line"; cat "$out.none"; exit 1; }
# The spawn as a still, and its series row at t = 0.
"$flock2" check "$scene" --quiet --out "$out" --frame 0 --set flock.0.count=50 > "$out.spawn" 2>&1 \
  || { echo "FAIL: --frame 0"; cat "$out.spawn"; exit 1; }
[ -s "$out-spawn/still.png" ] || { echo "FAIL: no still of the spawn"; cat "$out.spawn"; exit 1; }
[ "$(wc -l < "$out-spawn/series.csv")" -eq 2 ] || { echo "FAIL: the spawn flew steps"; exit 1; }
echo "check complete"
