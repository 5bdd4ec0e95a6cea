#pragma once
// Figures drawn by gnuplot (Debian's gnuplot-nox, installed by tools/setup.sh) from a run's CSVs.

#include <filesystem>
#include <string>

namespace flock2::cli {

/// Runs gnuplot on `script` (a file it writes next to the figures). Prints a warning naming the
/// fix and returns false if gnuplot is missing or fails; the CSVs stay usable either way.
bool runGnuplot(const std::filesystem::path& script, const std::string& text);

/// spectrogram.png (time x frequency, power in dB with a colour bar) and se.png (SE(t) with the
/// trend line and the spectral events marked) for a run folder with the spectrum outputs.
bool plotSpectrum(const std::filesystem::path& run_dir, const std::string& title,
                  double trend_slope, double trend_intercept);

}  // namespace flock2::cli
