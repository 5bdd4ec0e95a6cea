#pragma once
// `flock2 waves`: the paper's Fig. 8 pair, Flock2 vs Reynolds frequency analysis.

#include <string>
#include <vector>

namespace flock2::cli {

/// Options of the waves subcommand.
struct WavesOptions {
  std::string scenes = "scenes";  ///< folder with waves-flock2.toml and waves-reynolds.toml
  std::string out = "out/waves";
  std::vector<std::string> sets;  ///< --set overrides applied to both scenes
  int threads = 0;
  bool quiet = false;
};

/// Runs both scenes with the frequency analysis, draws each one's spectrogram and SE(t), and
/// writes summary.csv and summary.md. Returns the exit code (2 for a bad scene).
int runWaves(const WavesOptions& options);

}  // namespace flock2::cli
