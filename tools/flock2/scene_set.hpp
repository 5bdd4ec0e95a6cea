#pragma once
// Running a fixed set of scenes one after the other (flock2 energy, flock2 waves).

#include <optional>
#include <string>
#include <vector>

#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene.hpp"

namespace flock2::cli {

/// One scene of a set: its file stem under the scenes folder and a title for tables.
struct SetMember {
  std::string stem;
  std::string title;
};

/// Loads scenes/<stem>.toml for every member with `sets` (plus `extra`) applied. Prints every
/// scene error and returns nothing if any scene is bad.
std::optional<std::vector<Scene>> loadSet(const std::string& scenes_dir,
                                          const std::vector<SetMember>& members,
                                          std::vector<std::string> sets, const std::string& extra);

/// Runs each scene into out/<stem>, with a progress line per wall second unless `quiet`.
/// Returns nothing (after printing the error) if a run fails.
std::optional<std::vector<RunResult>> runSet(const std::vector<Scene>& scenes,
                                             const std::vector<SetMember>& members,
                                             const std::string& out, int threads, bool quiet);

}  // namespace flock2::cli
