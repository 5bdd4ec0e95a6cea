#pragma once
// Wall-time estimates of a run from the benchmark figures (`flock2 bench --csv`).

#include <filesystem>
#include <optional>
#include <string>

#include "flock2/scene/scene.hpp"

namespace flock2::cli {

/// An estimate of a run's flight time and the benchmark row it came from.
struct RunEstimate {
  double seconds = 0;           ///< birds x steps / bird_steps_per_s [s]
  double bird_steps_per_s = 0;  ///< of the benchmark row used
  double birds = 0;             ///< flock size of that row
  int threads = 0;              ///< thread count of that row
  std::string cpu, date;        ///< where and when it was measured
};

/// The repository's benchmark figures (benchmarks/results.csv of the source tree).
std::filesystem::path defaultBenchmarks();

/// Estimates the flight time of `scene` at `threads` from the benchmark CSV: the row of the same
/// model, sparse layout, nearest thread count, then nearest flock size (by ratio), latest date.
/// Rendering and analyses are not included. Empty if the file has no such row.
std::optional<RunEstimate> estimateRun(const Scene& scene, int threads,
                                       const std::filesystem::path& benchmarks);

}  // namespace flock2::cli
