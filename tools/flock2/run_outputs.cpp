#include "run_outputs.hpp"

#include <string>
#include <system_error>

namespace flock2::cli {
namespace {

namespace fs = std::filesystem;

// Everything a run or render writes at the top of its folder (scene_run.cpp, run_command.cpp,
// plots.cpp).
constexpr const char* kRunFiles[] = {"scene.toml",
                                     "series.csv",
                                     "summary.csv",
                                     "final_state.csv",
                                     "trajectory.csv",
                                     "trajectory.h5",
                                     "observables.csv",
                                     "energy.csv",
                                     "energy_birds.csv",
                                     "spectrum.csv",
                                     "spectrogram.csv",
                                     "events.csv",
                                     "spectrogram.png",
                                     "se.png",
                                     "spectrum.gp",
                                     "predators.csv",
                                     "catches.csv",
                                     "world.png",
                                     "world.gp",
                                     "series.png",
                                     "series.gp",
                                     "still.png",
                                     "video.mp4",
                                     "video.mp4.partial.mp4",
                                     "checkpoint.bin",
                                     "checkpoint-previous.bin",
                                     "checkpoint.bin.partial"};

// What `flock2 analyze` writes into RUN/analysis (analyze_command.cpp).
constexpr const char* kAnalysisFiles[] = {"field.md",
                                          "observables.csv",
                                          "correlation.csv",
                                          "correlation_lengths.csv",
                                          "cluster_events.csv",
                                          "r1_histogram.csv",
                                          "propagation.csv",
                                          "kymograph.csv",
                                          "kymograph_reach.csv",
                                          "analysis.gp",
                                          "correlation.png",
                                          "xi_vs_L.png",
                                          "r1_histogram.png",
                                          "kymograph.png",
                                          "propagation.png"};

int removeIfThere(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::remove(p, ec) ? 1 : 0;
}

template <std::size_t N>
int removeNamed(const fs::path& dir, const char* const (&names)[N]) {
  int removed = 0;
  for (const char* name : names) {
    removed += removeIfThere(dir / name);
    removed += removeIfThere(dir / (std::string(name) + ".partial"));
  }
  return removed;
}

// Removes `dir` if nothing is left in it.
void removeIfEmpty(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec) && fs::is_empty(dir, ec)) fs::remove(dir, ec);
}

}  // namespace

std::vector<std::string> runOutputFiles(const Scene& scene, bool still) {
  const OutputSettings& o = scene.output;
  std::vector<std::string> files = {"scene.toml", "series.csv", "series.png", "summary.csv"};
  auto add = [&files](bool on, std::initializer_list<const char*> names) {
    if (on) files.insert(files.end(), names.begin(), names.end());
  };
  add(o.final_state, {"final_state.csv"});
  add(o.trajectory_every > 0 && o.trajectory_format == TrajectoryFormat::kCsv, {"trajectory.csv"});
  add(o.trajectory_every > 0 && o.trajectory_format == TrajectoryFormat::kH5md, {"trajectory.h5"});
  add(o.observables, {"observables.csv"});
  add(o.energy, {"energy.csv", "energy_birds.csv"});
  add(o.spectrum, {"spectrum.csv", "spectrogram.csv", "events.csv", "spectrogram.png", "se.png"});
  add(!scene.predators.empty(), {"predators.csv", "catches.csv"});
  add(!scene.predators.empty() || !scene.obstacles.empty(), {"world.png"});
  add(still, {"still.png"});
  add(o.render && !still, {"frames/frame_*.png", "video.mp4"});
  add(o.checkpoint_every > 0, {"checkpoint.bin", "checkpoint-previous.bin"});
  return files;
}

int clearEarlierRun(const fs::path& dir) {
  int removed = removeNamed(dir, kRunFiles) + removeNamed(dir / "analysis", kAnalysisFiles);
  removeIfEmpty(dir / "analysis");
  std::error_code ec;
  const fs::path frames = dir / "frames";
  if (fs::is_directory(frames, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(frames, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png") {
        removed += removeIfThere(e.path());
      }
    }
    removeIfEmpty(frames);
  }
  return removed;
}

}  // namespace flock2::cli
