#pragma once
// Figures drawn by gnuplot (Debian's gnuplot-nox, installed by tools/setup.sh) from a run's CSVs.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace flock2::cli {

/// Runs gnuplot on `script` (a file it writes next to the figures). Prints a warning naming the
/// fix and returns false if gnuplot is missing or fails; the CSVs stay usable either way.
bool runGnuplot(const std::filesystem::path& script, const std::string& text);

/// A colour range of a spectrogram [dB re 1 (rad/s^2)^2].
struct DecibelRange {
  double low, high;
};

/// spectrogram.png (time x frequency, power in dB with a colour bar) and se.png (SE(t) with the
/// trend line and the spectral events marked) for a run folder with the spectrum outputs. With
/// `colours`, the colour bar spans that range (figures meant to be compared share one); without,
/// gnuplot fits it to the data.
bool plotSpectrum(const std::filesystem::path& run_dir, const std::string& title,
                  double trend_slope, double trend_intercept,
                  const DecibelRange* colours = nullptr);

/// The range of 10 log10(power) over the spectrogram.csv files of `run_dirs`, rounded out to
/// 10 dB, for one colour bar over all of them; empty when they hold no frame (a run shorter than
/// one window). Throws std::runtime_error if a file is unreadable.
std::optional<DecibelRange> sharedDecibelRange(const std::vector<std::filesystem::path>& run_dirs);

/// series.png: the run's series.csv over time in three panels (polarization and largest
/// cluster; nearest-neighbour distance and extents; speed and height).
bool plotSeries(const std::filesystem::path& run_dir, const std::string& title);

/// world.png for a run with obstacles and/or predators: with obstacles, the collisions so far and
/// the closest approach; with predators, the nearest predator-to-bird distance, the fraction of
/// birds reacting, and the catches. `column` maps a series.csv column name to its 1-based index.
bool plotWorld(const std::filesystem::path& run_dir, const std::string& title, bool obstacles,
               bool predators, const std::function<int(const std::string&)>& column);

}  // namespace flock2::cli
