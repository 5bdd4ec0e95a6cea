// libFuzzer harness for the scene loader (issue 9). Input: scene TOML text, optionally followed
// by a line "--" and one "key=value" override per line. The loader must return a Scene or throw
// SceneError, never crash or hang; and a scene it accepts must round-trip: its resolved TOML
// parses back to a scene with the identical resolved TOML.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "flock2/scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (const auto split = input.find("\n--\n"); split != std::string::npos) {
    std::size_t start = split + 4;
    while (start < input.size()) {
      std::size_t end = input.find('\n', start);
      if (end == std::string::npos) end = input.size();
      overrides.push_back(input.substr(start, end - start));
      start = end + 1;
    }
    input.resize(split);
  }
  try {
    const flock2::Scene scene = flock2::parseScene(input, "fuzz", overrides);
    const std::string resolved = flock2::resolvedSceneToml(scene);
    const flock2::Scene again = flock2::parseScene(resolved, "fuzz");
    if (flock2::resolvedSceneToml(again) != resolved) {
      std::fprintf(stderr, "round trip changed the scene:\n%s\n", resolved.c_str());
      std::abort();
    }
  } catch (const flock2::SceneError&) {
    // A bad scene is an error message: the expected outcome for most inputs.
  }
  return 0;
}
