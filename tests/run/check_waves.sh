#!/usr/bin/env bash
# flock2 waves end to end on 200-bird versions of the two wave scenes: every output, and the
# spectra's values against the definitions the spectrum unit tests establish (bins, bands, the
# frame interval, the summary's means). Usage: check_waves.sh FLOCK2 SCENES OUT
set -u
flock2=$1 scenes=$2 out=$3
rm -rf "$out"
"$flock2" waves --scenes "$scenes" --out "$out" --quiet --threads 2 \
  --set flock.0.count=200 simulation.duration=4 simulation.settle_time=1 > "$out.log" 2>&1 \
  || { echo "FAIL: flock2 waves"; cat "$out.log"; exit 1; }
for f in summary.csv summary.md waves-flock2/spectrogram.png waves-flock2/se.png \
    waves-reynolds/spectrogram.png waves-reynolds/spectrum.csv waves-reynolds/events.csv; do
  [ -s "$out/$f" ] || { echo "FAIL: missing $out/$f"; exit 1; }
done
for m in waves-flock2 waves-reynolds; do
  d="$out/$m"
  # dt 5 ms, N = 512, hop 8: bins of 1/(N dt) = 0.390625 Hz from 0 to 100 Hz (257 per frame),
  # a frame every 40 ms; each frame's SE and bands are sums of its bins (eq. 33, Appendix B).
  awk -F, 'function near(a, b) { d = a - b; if (d < 0) d = -d; return d <= 1e-6 * (b < 0 ? -b : b) + 1e-9 }
    function fail(what) { print "FAIL: " what; bad = 1; exit 1 }
    NR == FNR { if (FNR > 1) { t[FNR - 1] = $1; se[$1] = $2; lo[$1] = $3; hi[$1] = $4; nf = FNR - 1 } next }
    FNR == 1 { next }
    { f = $2 + 0; p = $3 + 0; bins[$1] += 1
      if (bins[$1] == 1 && f != 0) fail("frame " $1 " starts at " f " Hz")
      if (!near(f, (bins[$1] - 1) * 0.390625)) fail("bin " bins[$1] " at " f " Hz")
      if (f > 0 && f < 50) s[$1] += p
      if (f > 0 && f < 25) l[$1] += p
      if (f >= 75 && f < 100) h[$1] += p }
    END { if (bad) exit 1
      if (nf < 10) fail(nf " frames")
      for (k = 1; k <= nf; ++k) { x = t[k]
        if (bins[x] != 257) fail("frame " x " has " bins[x] " bins")
        if (k > 1 && !near(x - t[k - 1], 0.04)) fail("frame interval " x - t[k - 1])
        if (!near(s[x], se[x]) || !near(l[x], lo[x]) || !near(h[x], hi[x])) fail("frame " x " band sums")
        mlo += lo[x]; mhi += hi[x] }
      print mlo / nf, mhi / nf > "/dev/stderr" }' "$d/spectrum.csv" "$d/spectrogram.csv" \
    2> "$d.means" || exit 1
  # The summary's bands are the means over the frames after the settle time (all of them here).
  read -r mlo mhi < "$d.means"
  awk -F, -v m="$m" -v mlo="$mlo" -v mhi="$mhi" '$1 == m {
      dl = $8 - mlo; dh = $9 - mhi; if (dl < 0) dl = -dl; if (dh < 0) dh = -dh
      if (dl > 1e-4 * mlo || dh > 1e-4 * mhi) { print "FAIL: " m " summary bands " $8 " " $9 " vs " mlo " " mhi; exit 1 }
      found = 1 }
    END { if (!found) { print "FAIL: no summary row for " m; exit 1 } }' "$out/summary.csv" || exit 1
done
echo "waves outputs complete"
