#!/usr/bin/env bash
# A run stopped by SIGINT (and one by SIGTERM) finishes its step, closes every file and exits
# non-zero, leaving only complete CSV files. Usage: check_interrupt.sh FLOCK2 SCENE OUTDIR
set -u
flock2=$1 scene=$2 out=$3
for sig in INT TERM; do
  dir="$out/$sig"
  rm -rf "$dir"
  mkdir -p "$out"
  "$flock2" run "$scene" --quiet --threads 2 --out "$dir" \
    --set simulation.duration=600 output.trajectory_every=50 >/dev/null 2>"$dir.err" &
  pid=$!
  for _ in $(seq 100); do [ -f "$dir/series.csv.partial" ] && break; sleep 0.1; done
  sleep 1.5
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -ne 0 ] || { echo "FAIL: exit 0 after SIG$sig"; exit 1; }
  grep -q "interrupted at t = " "$dir.err" || { echo "FAIL: no message"; cat "$dir.err"; exit 1; }
  ls "$dir"/*.partial >/dev/null 2>&1 && { echo "FAIL: .partial files left"; exit 1; }
  for f in "$dir"/*.csv; do
    awk -F, -v f="$f" 'NR == 1 { n = NF; next } NF != n { print "FAIL: " f ":" NR; bad = 1 }
      END { if (NR < 2) { print "FAIL: " f " has no rows"; bad = 1 } exit bad }' "$f" || exit 1
  done
  echo "SIG$sig: exit $rc, $(wc -l < "$dir/series.csv") series rows, files: $(cd "$dir" && ls | tr '\n' ' ')"
done
echo "interrupt outputs complete"
