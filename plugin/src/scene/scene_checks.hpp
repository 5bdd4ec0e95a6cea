#pragma once
// The checks of a scene that need several keys at once (bounds, spawns, speeds, the attitude
// servo against dt, obstacles, predators), run after every key has been read.

#include <map>
#include <string>
#include <vector>

#include "scene_toml.hpp"

namespace flock2::schema {

/// The reader of every table of a scene file, by table name, for the checks' positions.
struct SceneReaders {
  std::map<std::string, TableReader> tables;
  std::map<std::string, std::vector<TableReader>> arrays;
};

/// Checks the combinations of `s`, adding located errors to `ctx`. May move a settle time that
/// a short `--set` duration made too long (with a warning).
void checkScene(Scene& s, Context& ctx, SceneReaders& readers);

}  // namespace flock2::schema
