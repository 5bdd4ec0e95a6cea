#pragma once
// Reading scenes from TOML, with every mistake reported before anything runs.

#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "flock2/scene/scene.hpp"

namespace flock2 {

/// A scene that cannot run. Each message is one line, "file:line:column: [table] key: what was
/// expected, what was found", with a suggestion for a misspelt key.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

/// Loads `path`. `overrides` are "key.path=value" strings (value in TOML syntax, e.g.
/// "social.boundary=0", "flock.0.count=500", "world.wind=[1,0,0]") applied before checking.
/// Throws SceneError listing every problem found.
Scene loadScene(const std::filesystem::path& path, std::span<const std::string> overrides = {});

/// Parses scene text; `name` is used in messages in place of a file name.
Scene parseScene(const std::string& text, const std::string& name,
                 std::span<const std::string> overrides = {});

/// The scene as TOML with every key present, doubles printed to round-trip exactly, and a
/// header naming the program version. Loading it gives back an identical Scene.
std::string resolvedSceneToml(const Scene& scene);

}  // namespace flock2
