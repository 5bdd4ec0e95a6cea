#include "scene_set.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>

#include "flock2/scene/scene_loader.hpp"
#include "run_outputs.hpp"

namespace flock2::cli {

std::optional<std::vector<Scene>> loadSet(const std::string& scenes_dir,
                                          const std::vector<SetMember>& members,
                                          std::vector<std::string> sets, const std::string& extra) {
  if (!extra.empty()) sets.push_back(extra);
  std::vector<Scene> scenes;
  for (const SetMember& m : members) {
    try {
      scenes.push_back(loadScene(std::filesystem::path(scenes_dir) / (m.stem + ".toml"), sets));
    } catch (const SceneError& e) {
      for (const std::string& msg : e.messages()) std::fprintf(stderr, "error: %s\n", msg.c_str());
      return std::nullopt;
    }
  }
  return scenes;
}

std::optional<std::vector<RunResult>> runSet(const std::vector<Scene>& scenes,
                                             const std::vector<SetMember>& members,
                                             const std::string& out, int threads, bool quiet) {
  std::vector<RunResult> results;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    RunOptions run;
    run.out_dir = std::filesystem::path(out) / members[i].stem;
    run.threads = threads > 0 ? threads : omp_get_num_procs();
    const std::string title = members[i].title;
    if (!quiet) {
      run.progress = [title](const RunProgress& p) {
        std::fprintf(stderr, "%s: t = %.1f / %.1f s, %.0f s elapsed\n", title.c_str(), p.time,
                     p.duration, p.wall_seconds);
      };
    }
    // Each member's folder holds that run only, as for flock2 run.
    if (const int removed = clearEarlierRun(run.out_dir)) {
      std::fprintf(stderr, "%s: removed %d file%s of an earlier run from %s\n", title.c_str(),
                   removed, removed == 1 ? "" : "s", run.out_dir.string().c_str());
    }
    try {
      results.push_back(runScene(scenes[i], run));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return std::nullopt;
    }
  }
  return results;
}

}  // namespace flock2::cli
