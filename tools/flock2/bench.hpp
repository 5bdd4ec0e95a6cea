#pragma once
// `flock2 bench`: fixed scenes, fixed steps, ms per step by stage and bird-steps per second.

#include <string>
#include <vector>

namespace flock2::cli {

/// Options of the bench subcommand.
struct BenchOptions {
  std::vector<int> birds = {1000, 5000, 10000};  ///< flock sizes to run
  int settle_steps = 400;                        ///< steps flown before timing (2 s at 5 ms)
  int steps = 200;                               ///< timed steps
  int threads = 0;                               ///< 0 = all cores
  std::string csv;                               ///< append results here (empty = do not write)
  double dbvt_margin = 0.5;  ///< Bullet's gDbvtMargin [m] (flock2 run's default; 0.05 is Bullet's)
  std::vector<std::string> layouts = {"sparse", "dense"};  ///< spawn densities (see bench.cpp)
  std::vector<std::string> models = {"flock2"};            ///< "flock2" and/or "reynolds"
  bool bullet_zones = false;  ///< also time Bullet's BT_PROFILE zones and print them per row
  bool reference =
      true;            ///< also time the same bodies without the flock (stock and parallel world)
  bool bypass = true;  ///< ParallelDynamicsWorld's free-body solver path and parallel AABBs
};

/// Runs the benchmark and prints a table. Returns the exit code.
int runBench(const BenchOptions& options);

}  // namespace flock2::cli
