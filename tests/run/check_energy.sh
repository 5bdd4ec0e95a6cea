#!/usr/bin/env bash
# flock2 energy end to end on 200-bird versions of the three energy scenes: every output, and the
# table's values against what the energy unit tests establish. Usage: check_energy.sh FLOCK2 SCENES OUT
# Flown with Appendix A's flight law (k_r 250 ms, constant thrust k_power, no speed hold), under
# which every bird stays inside the speed band, so that P_accel has its closed form.
set -u
flock2=$1 scenes=$2 out=$3
rm -rf "$out"
"$flock2" energy --scenes "$scenes" --out "$out" --quiet --threads 2 \
  --set flock.0.count=200 simulation.duration=1.5 simulation.settle_time=0.5 \
  flight.cruise_hold_time=0 flight.reaction_time=0.25 > "$out.log" 2>&1 \
  || { echo "FAIL: flock2 energy"; cat "$out.log"; exit 1; }
for f in table.csv table.md fig5_pmech_vs_speed.png fig6_pturn_vs_speed.png \
    energy-flock2/energy_birds.csv energy-kinematic/energy.csv energy-reynolds/energy.csv; do
  [ -s "$out/$f" ] || { echo "FAIL: missing $out/$f"; exit 1; }
done
grep -q "P_turn" "$out/table.md" || { echo "FAIL: table.md has no P_turn row"; exit 1; }
# A scene's value: key = value of the first [flight] (the birds'), from its resolved scene.
key() { awk -v k="$2" '/^\[flight\]/ { f = 1 } f && $1 == k { print $3; exit }' "$out/$1/scene.toml"; }
# Column 3 (torque), 4 (kinematic) and 5 (Reynolds) of table.csv, checked by awk.
awk -F, -v thrust="$(key energy-flock2 thrust)" -v mass="$(key energy-flock2 mass)" \
    -v dt="$(awk '$1 == "dt" { print $3; exit }' "$out/energy-flock2/scene.toml")" '
  function near(a, b, tol) { return (a - b < 0 ? b - a : a - b) <= tol }
  function fail(what) { print "FAIL: " what; bad = 1 }
  { gsub(/"/, "", $1); for (c = 3; c <= 5; ++c) v[$1, c] = $c }
  END {
    for (c = 3; c <= 5; ++c) {
      # P_mech is the sum of its four parts (paper eq. 29).
      s = v["P_lift", c] + v["P_drag", c] + v["P_accel", c] + v["P_turn", c]
      if (!near(v["P_mech", c], s, 1e-5 * s)) fail("column " c ": P_mech " v["P_mech", c] " is not the sum " s)
      if (!(v["Ave. speed", c] > 5 && v["Ave. speed", c] < 20)) fail("column " c ": mean speed " v["Ave. speed", c])
    }
    for (c = 3; c <= 4; ++c) {
      # Thrust along the airflow does no turning work, and its P_accel is k_power^2 dt / m.
      if (!near(v["P_turn", c], 0, 1e-12)) fail("column " c ": P_turn " v["P_turn", c] " is not 0")
      pa = thrust * thrust * dt / mass
      if (!near(v["P_accel", c], pa, 1e-5 * pa)) fail("column " c ": P_accel " v["P_accel", c] " is not k_power^2 dt / m = " pa)
      # The work rate of drag is minus the drag power, and the Flock2 models have no speed band.
      if (!near(v["drag work F.v", c], -v["P_drag", c], 1e-6 * v["P_drag", c])) fail("column " c ": drag work")
      if (v["speed-band force work", c] != 0 || v["social force work F.v", c] != 0) fail("column " c ": social or speed-band work")
    }
    # The Reynolds baseline flies by social and speed-band forces alone: no aerodynamic work.
    if (v["drag work F.v", 5] != 0 || v["lift work F.v", 5] != 0 || v["thrust work F.v", 5] != 0) fail("Reynolds aerodynamic work")
    if (!(v["speed-band force work", 5] > 0)) fail("Reynolds speed-band work " v["speed-band force work", 5])
    exit bad
  }' "$out/table.csv" || { cat "$out/table.csv"; exit 1; }
# The table's torque column is the mean of the per-bird rows.
awk -F, 'NR == FNR { if (FNR == 2) mech = $5; next }
         FNR > 1 { s += $6; n += 1 }
         END { m = s / n; d = m - mech; if (d < 0) d = -d; if (n != 200 || d > 1e-6 * mech) {
               print "FAIL: mean of " n " birds P_mech " m " vs " mech; exit 1 } }' \
  "$out/energy-flock2/energy.csv" "$out/energy-flock2/energy_birds.csv" || exit 1
echo "energy outputs complete"
