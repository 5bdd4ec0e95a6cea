#!/usr/bin/env bash
# A sweep that is interrupted and restarted runs only the missing variants; the job files it
# writes run a variant from another working folder, skip a finished one, and the sweep then
# collects it. Usage: check_sweep.sh FLOCK2 SCENE OUTDIR
set -u
flock2=$1 scene=$2 out=$3
rm -rf "$out" "$out.elsewhere"
args=(sweep "$scene" --vary social.fov=200:360:80 --repeat 2 --jobs 2 --out "$out"
      --set flock.0.count=60 simulation.duration=1 simulation.settle_time=0.2)
# The job files alone: absolute paths, one thread per job unless FLOCK2_THREADS says otherwise.
"$flock2" "${args[@]}" --jobs-only > "$out.jobs" 2>&1 || { echo "FAIL: --jobs-only"; cat "$out.jobs"; exit 1; }
[ "$(wc -l < "$out/jobs.txt")" -eq 6 ] || { echo "FAIL: jobs.txt"; exit 1; }
grep -q "#SBATCH --array=0-5" "$out/slurm.sh" || { echo "FAIL: slurm.sh array"; exit 1; }
grep -q "##SBATCH --time=" "$out/slurm.sh" || { echo "FAIL: slurm.sh placeholders"; exit 1; }
grep -q "collect sweep.csv" "$out/README.txt" || { echo "FAIL: README.txt"; exit 1; }
grep -q 'FLOCK2_THREADS:-1' "$out/jobs.txt" || { echo "FAIL: threads per job"; exit 1; }
grep -q -- "#SBATCH --requeue" "$out/slurm.sh" || { echo "FAIL: slurm.sh requeue"; exit 1; }
grep -q -- "#SBATCH --signal=B:TERM@120" "$out/slurm.sh" || { echo "FAIL: slurm.sh signal"; exit 1; }
grep -q "scontrol requeue" "$out/slurm.sh" || { echo "FAIL: slurm.sh requeues"; exit 1; }
bash -n "$out/slurm.sh" || { echo "FAIL: slurm.sh is not valid bash"; exit 1; }
# Line 1 run from another folder, by a copy of the job list: the run lands in the sweep folder.
mkdir -p "$out.elsewhere"
line=$(sed -n 1p "$out/jobs.txt")
(cd "$out.elsewhere" && bash -c "$line") || { echo "FAIL: job line 1 from another folder"; exit 1; }
first_run=$(ls -d "$out"/social.fov=200/seed-1)
[ -s "$first_run/summary.csv" ] || { echo "FAIL: job line 1 wrote no summary.csv"; exit 1; }
[ -z "$(ls -A "$out.elsewhere")" ] || { echo "FAIL: the job wrote into its working folder"; exit 1; }
# Run again: finished, so skipped (its log is not written again).
rm "$first_run.log"
(cd "$out.elsewhere" && bash -c "$line") || { echo "FAIL: rerun of line 1"; exit 1; }
[ ! -e "$first_run.log" ] || { echo "FAIL: a finished job ran again"; exit 1; }
# A run stopped with a checkpoint (as by a time limit) is resumed by its job line.
second_run="$out/social.fov=200/seed-2"
"$flock2" run "$scene" --quiet --out "$second_run" --until 0.5 --set flock.0.count=60 \
  simulation.duration=1 simulation.settle_time=0.2 social.fov=200 simulation.seed=2 \
  > "$out.stopped" 2>&1 || { echo "FAIL: --until"; cat "$out.stopped"; exit 1; }
[ -e "$second_run/checkpoint.bin" ] && [ ! -e "$second_run/summary.csv" ] ||
  { echo "FAIL: no checkpoint after --until"; exit 1; }
line=$(sed -n 2p "$out/jobs.txt")
(cd "$out.elsewhere" && bash -c "$line") || { echo "FAIL: job line 2 (resume)"; exit 1; }
grep -q "resumed at t = 0.500 s" "$second_run.log" || { echo "FAIL: not resumed"; cat "$second_run.log"; exit 1; }
[ -s "$second_run/summary.csv" ] || { echo "FAIL: the resumed run wrote no summary.csv"; exit 1; }
# The sweep itself runs the other four and collects all six.
"$flock2" "${args[@]}" > "$out.first" 2>&1 || { echo "FAIL: first sweep"; cat "$out.first"; exit 1; }
grep -q "2 finished, 4 to run" "$out.first" || { echo "FAIL: first plan"; cat "$out.first"; exit 1; }
[ "$(wc -l < "$out/sweep.csv")" -eq 7 ] || { echo "FAIL: sweep.csv rows"; exit 1; }
# Lose two runs (as if the sweep had been killed before they finished), then resume.
rm -rf "$out/social.fov=280"
"$flock2" "${args[@]}" > "$out.second" 2>&1 || { echo "FAIL: second sweep"; exit 1; }
grep -q "4 finished, 2 to run" "$out.second" || { echo "FAIL: resume plan"; cat "$out.second"; exit 1; }
[ "$(grep -c 'done$' "$out.second")" -eq 2 ] || { echo "FAIL: reran too much"; cat "$out.second"; exit 1; }
for f in sweep_polarization.png sweep_mean_nn_distance_m.png; do
  [ -s "$out/$f" ] || { echo "FAIL: missing $f"; exit 1; }
done
[ ! -e "$out/sweep_spectral_events.png" ] || { echo "FAIL: a figure of a metric no run measured"; exit 1; }
# Another --set into the same folder is refused: its finished runs are not this sweep's.
"$flock2" "${args[@]}" --set flock.0.count=70 > "$out.other" 2>&1 &&
  { echo "FAIL: a different sweep resumed into the folder"; cat "$out.other"; exit 1; }
grep -q "holds another sweep" "$out.other" || { echo "FAIL: refusal message"; cat "$out.other"; exit 1; }
grep -q "give another --out" "$out.other" || { echo "FAIL: refusal names no fix"; exit 1; }
echo "sweep resume complete"
