#pragma once
// Figures drawn by gnuplot (Debian's gnuplot-nox, installed by tools/setup.sh) from a run's CSVs.

#include <filesystem>
#include <functional>
#include <string>

namespace flock2::cli {

/// Runs gnuplot on `script` (a file it writes next to the figures). Prints a warning naming the
/// fix and returns false if gnuplot is missing or fails; the CSVs stay usable either way.
bool runGnuplot(const std::filesystem::path& script, const std::string& text);

/// spectrogram.png (time x frequency, power in dB with a colour bar) and se.png (SE(t) with the
/// trend line and the spectral events marked) for a run folder with the spectrum outputs.
bool plotSpectrum(const std::filesystem::path& run_dir, const std::string& title,
                  double trend_slope, double trend_intercept);

/// world.png for a run with obstacles and/or predators: with obstacles, the collisions so far and
/// the closest approach; with predators, the nearest predator-to-bird distance, the fraction of
/// birds reacting, and the catches. `column` maps a series.csv column name to its 1-based index.
bool plotWorld(const std::filesystem::path& run_dir, const std::string& title, bool obstacles,
               bool predators, const std::function<int(const std::string&)>& column);

}  // namespace flock2::cli
