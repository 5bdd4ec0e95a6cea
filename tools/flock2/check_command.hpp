#pragma once
// `flock2 check SCENE`: validate a scene and say what a run of it would do, without running it.

#include <string>
#include <vector>

namespace flock2::cli {

/// Options of the check subcommand.
struct CheckOptions {
  std::string scene;              ///< scene file
  std::vector<std::string> sets;  ///< --set key=value overrides
  long long seed = -1;            ///< --seed; -1 keeps the scene's
  std::string out;                ///< --out: the folder a run would write (default out/<name>)
  int threads = 0;                ///< --threads the estimate is for; 0 = all cores
  bool quiet = false;             ///< no resolved scene, only the summary lines
  double frame = -1;              ///< --frame 0: also write a still of the spawn
  std::string benchmarks;         ///< --benchmarks: results CSV (default the repository's)
};

/// Loads the scene (every error, as flock2 run reports them), prints the resolved scene, the
/// files a run writes and an estimate of its wall time from the benchmark figures. Returns the
/// exit code: 0 valid, 2 bad scene or options.
int runCheck(const CheckOptions& options);

}  // namespace flock2::cli
