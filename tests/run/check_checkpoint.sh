#!/usr/bin/env bash
# SIGTERM mid-run writes a checkpoint and exits 130; `flock2 run --resume DIR` continues the run
# and its files come out byte for byte as those of the run flown without a break; a checkpoint
# of another scene, and a finished run, are refused. Usage: check_checkpoint.sh FLOCK2 SCENE OUT
set -u
flock2=$1 scene=$2 out=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
"$flock2" run "$scene" --quiet --threads 2 --out "$out/whole" > /dev/null 2>&1 || fail "whole run"
"$flock2" run "$scene" --quiet --threads 2 --out "$out/term" > /dev/null 2> "$out/term.err" &
pid=$!
for _ in $(seq 500); do
  rows=$(cat "$out/term/series.csv.partial" 2>/dev/null | wc -l)
  [ "$rows" -gt 15 ] && break
  sleep 0.01
done
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || fail "exit $rc after SIGTERM (the run may have ended first)"
grep -q "continue with: flock2 run --resume $out/term" "$out/term.err" || fail "no resume line"
[ -s "$out/term/checkpoint.bin" ] || fail "no checkpoint.bin"
stopped=$(grep -o "at t = [0-9.]* s" "$out/term.err" | head -1)
"$flock2" run --resume "$out/term" --quiet --threads 1 > /dev/null 2> "$out/resume.err" ||
  { cat "$out/resume.err"; fail "resume"; }
grep -q "resumed at t = " "$out/resume.err" || fail "not resumed"
same=0
# The data files (the figures and their gnuplot scripts name the folder and the scene file).
for f in "$out/whole"/*.csv "$out/whole/scene.toml"; do
  name=$(basename "$f")
  if [ "$name" = summary.csv ]; then  # without wall_s, the wall time
    cmp -s <(sed 's/,[^,]*$//' "$f") <(sed 's/,[^,]*$//' "$out/term/$name") || fail "$name differs"
  else
    cmp -s "$f" "$out/term/$name" || fail "$name differs after the resume"
  fi
  same=$((same + 1))
done
[ "$same" -ge 12 ] || fail "only $same files compared"
# A finished run has nothing to resume.
"$flock2" run --resume "$out/term" --quiet > /dev/null 2> "$out/finished.err"
[ $? -eq 2 ] && grep -q "has finished" "$out/finished.err" || fail "a finished run resumed"
# Another scene's checkpoint is refused, naming the scene hash.
"$flock2" run "$scene" --quiet --until 1 --out "$out/a" > /dev/null 2>&1 || fail "--until a"
"$flock2" run "$scene" --quiet --until 1 --seed 99 --out "$out/b" > /dev/null 2>&1 || fail "--until b"
cp "$out/b/checkpoint.bin" "$out/a/checkpoint.bin"
"$flock2" run --resume "$out/a" --quiet > /dev/null 2> "$out/foreign.err"
[ $? -eq 2 ] && grep -q "belongs to another scene (scene hash" "$out/foreign.err" ||
  { cat "$out/foreign.err"; fail "a foreign checkpoint was not refused"; }
echo "SIGTERM $stopped, resumed: $same files byte for byte; checkpoint resume complete"
