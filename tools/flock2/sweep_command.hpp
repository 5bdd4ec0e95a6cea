#pragma once
// `flock2 sweep`: one scene over a range of one key, each variant its own process.

#include <string>
#include <vector>

namespace flock2::cli {

/// Options of the sweep subcommand.
struct SweepOptions {
  std::string scene;              ///< the scene file
  std::string vary;               ///< key=start:stop:step, e.g. social.fov=90:360:30
  int repeat = 1;                 ///< seeds per value: the scene's seed, +1, ...
  int jobs = 1;                   ///< runs at once
  std::string out;                ///< default out/<scene name>-sweep
  std::vector<std::string> sets;  ///< --set overrides for every variant
  bool jobs_only = false;         ///< write jobs.txt and slurm.sh, run nothing
};

/// Runs every variant not yet finished (a variant is finished when its folder has summary.csv),
/// then collects sweep.csv and one PNG per metric against the swept value. Always writes
/// jobs.txt (one command per line, for GNU parallel) and slurm.sh (a job array over it).
/// Returns the exit code: 0, 1 if a run failed, 2 for bad options or a bad scene.
int runSweep(const SweepOptions& options);

}  // namespace flock2::cli
