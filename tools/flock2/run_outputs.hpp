#pragma once
// The files `flock2 run` and `flock2 render` own in their output folder.

#include <filesystem>
#include <string>
#include <vector>

#include "flock2/scene/scene.hpp"

namespace flock2::cli {

/// Removes what an earlier run, render or `flock2 analyze` wrote into `dir`: only the names
/// flock2 writes (with their unfinished ".partial" forms), frames/frame_*.png and the analysis/
/// folder's files; anything else is left alone. Returns the number of files removed.
int clearEarlierRun(const std::filesystem::path& dir);

/// The files a run of `scene` writes into its folder, in the order the README lists them
/// (`still`: flock2 render --frame; `frames`: output.render).
std::vector<std::string> runOutputFiles(const Scene& scene, bool still);

}  // namespace flock2::cli
