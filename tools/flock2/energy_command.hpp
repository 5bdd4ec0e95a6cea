#pragma once
// `flock2 energy`: the paper's Table 1 and Figs. 5-6 from three scenes.

#include <string>
#include <vector>

namespace flock2::cli {

/// Options of the energy subcommand.
struct EnergyOptions {
  std::string scenes = "scenes";   ///< folder with energy-{flock2,kinematic,reynolds}.toml
  std::string out = "out/energy";  ///< output folder
  std::vector<std::string> sets;   ///< --set overrides applied to all three scenes
  int threads = 0;                 ///< 0 = all cores
  bool quiet = false;
};

/// Runs the three scenes, writes table.csv, table.md, fig5_pmech_vs_speed.png and
/// fig6_pturn_vs_speed.png. Returns the exit code (2 for a bad scene).
int runEnergy(const EnergyOptions& options);

}  // namespace flock2::cli
