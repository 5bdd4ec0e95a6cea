// frames/frame_NNNNN.png ([render] fps frames per simulated second from t = 0, when
// output.render) and still.png (the end state, when RunOptions::still), off-screen.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "flock2/render/image.hpp"
#include "flock2/render/offscreen_context.hpp"
#include "flock2/render/scene_renderer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

class FramesOutput final : public RunOutput {
 public:
  explicit FramesOutput(const RunContext& run)
      : gl_(int(run.scene.render.width), int(run.scene.render.height)),
        painter_(run.world, run.instance, run.scene.render),
        every_(std::max(1L, std::lround(1.0 / (run.scene.render.fps * run.dt)))),
        frames_(run.scene.output.render) {
    if (frames_) std::filesystem::create_directories(run.options.out_dir / "frames");
  }

  void afterStep(const RunContext& run, long step) override {
    last_step_ = step;
    if (!frames_ || step % every_ != 0) return;
    const auto t0 = std::chrono::steady_clock::now();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05ld.png", run.result->frames);
    writePng(run.options.out_dir / "frames" / name, painter_.render(step * run.dt));
    ++run.result->frames;
    addTime(run, t0);
  }
  void saveState(StateWriter& out) const override {
    out.section("FRAM");
    out.put(std::int64_t(last_step_));
  }
  void loadState(StateReader& in) override {
    in.section("FRAM");
    last_step_ = long(in.get<std::int64_t>());
  }
  void finish(const RunContext& run) override {
    if (!run.options.still) return;
    const auto t0 = std::chrono::steady_clock::now();
    writePng(run.options.out_dir / "still.png", painter_.render(last_step_ * run.dt));
    addTime(run, t0);
  }

 private:
  static void addTime(const RunContext& run, std::chrono::steady_clock::time_point t0) {
    run.result->render_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  OffscreenContext gl_;  // before the painter: the renderer needs the context current
  SceneRenderer painter_;
  long every_;
  bool frames_;
  long last_step_ = 0;
};

}  // namespace

std::unique_ptr<RunOutput> makeFramesOutput(const RunContext& run) {
  return std::make_unique<FramesOutput>(run);
}

}  // namespace flock2
