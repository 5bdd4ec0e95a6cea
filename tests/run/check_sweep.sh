#!/usr/bin/env bash
# A sweep that is interrupted and restarted runs only the missing variants; the job list and the
# Slurm script cover every run. Usage: check_sweep.sh FLOCK2 SCENE OUTDIR
set -u
flock2=$1 scene=$2 out=$3
rm -rf "$out"
args=(sweep "$scene" --vary social.fov=200:360:80 --repeat 2 --jobs 2 --out "$out"
      --set flock.0.count=60 simulation.duration=1 simulation.settle_time=0.2)
"$flock2" "${args[@]}" > "$out.first" 2>&1 || { echo "FAIL: first sweep"; cat "$out.first"; exit 1; }
grep -q "0 finished, 6 to run" "$out.first" || { echo "FAIL: first plan"; cat "$out.first"; exit 1; }
[ "$(wc -l < "$out/sweep.csv")" -eq 7 ] || { echo "FAIL: sweep.csv rows"; exit 1; }
# Lose two runs (as if the sweep had been killed before they finished), then resume.
rm -rf "$out/social.fov=280" 
"$flock2" "${args[@]}" > "$out.second" 2>&1 || { echo "FAIL: second sweep"; exit 1; }
grep -q "4 finished, 2 to run" "$out.second" || { echo "FAIL: resume plan"; cat "$out.second"; exit 1; }
[ "$(grep -c 'done$' "$out.second")" -eq 2 ] || { echo "FAIL: reran too much"; cat "$out.second"; exit 1; }
[ "$(wc -l < "$out/jobs.txt")" -eq 6 ] || { echo "FAIL: jobs.txt"; exit 1; }
grep -q "#SBATCH --array=0-5" "$out/slurm.sh" || { echo "FAIL: slurm.sh"; exit 1; }
for f in sweep_spectral_events.png sweep_polarization.png; do
  [ -s "$out/$f" ] || { echo "FAIL: missing $f"; exit 1; }
done
echo "sweep resume complete"
