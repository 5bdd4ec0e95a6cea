// trajectory.csv or trajectory.h5 (output.trajectory_format): every bird's position, velocity,
// orientation and angular velocity every output.trajectory_every steps from step 0.
#include <optional>

#include "flock2/io/csv_writer.hpp"
#include "flock2/io/h5md_writer.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/version.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

class CsvTrajectoryOutput final : public RunOutput {
 public:
  explicit CsvTrajectoryOutput(const RunContext& run)
      : every_(run.scene.output.trajectory_every),
        csv_(run.options.out_dir / "trajectory.csv",
             {"step", "time_s", "bird", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "qw",
              "qx", "qy", "qz", "wx_radps", "wy_radps", "wz_radps"},
             run.resumeAt("trajectory.csv")) {}

  void afterStep(const RunContext& run, long step) override {
    if (step % every_ != 0) return;
    const FlockSnapshot& state = run.state(step);
    for (std::size_t i = 0; i < state.size(); ++i) {
      const Vec3& p = state.position[i];
      const Vec3& v = state.velocity[i];
      const Quat& q = state.orientation[i];
      const Vec3& w = state.angular_velocity[i];
      csv_.row({double(step), step * run.dt, double(i), p.x(), p.y(), p.z(), v.x(), v.y(), v.z(),
                q.w(), q.x(), q.y(), q.z(), w.x(), w.y(), w.z()});
    }
  }
  void flush() override { csv_.flush(); }
  void finish(const RunContext&) override { csv_.flush(); }

 private:
  long every_;
  CsvWriter csv_;
};

// What the H5MD file says of the scene: its box (periodic in x and z when the world wraps), each
// bird's [[flock]] entry, the resolved scene and this program's version.
H5mdInfo h5mdInfo(const Scene& scene) {
  H5mdInfo info;
  info.creator_version = std::string(kVersion) + " (commit " + commitId() + ")";
  info.box.edges = scene.world.max - scene.world.min;
  info.box.periodic = {scene.world.wrap, false, scene.world.wrap};
  for (std::size_t k = 0; k < scene.flocks.size(); ++k)
    info.species.insert(info.species.end(), std::size_t(scene.flocks[k].count), std::int32_t(k));
  info.parameters = resolvedSceneToml(scene);
  return info;
}

// Resuming, the file is opened by loadState(), which knows how many frames to keep.
class H5mdTrajectoryOutput final : public RunOutput {
 public:
  explicit H5mdTrajectoryOutput(const RunContext& run)
      : every_(run.scene.output.trajectory_every),
        path_(run.options.out_dir / "trajectory.h5"),
        birds_(std::size_t(run.scene.birdCount())) {
    if (!run.resuming) h5_.emplace(path_, birds_, h5mdInfo(run.scene));
  }

  void afterStep(const RunContext& run, long step) override {
    if (step % every_ != 0) return;
    h5_->frame(step, step * run.dt, run.state(step));  // flushed: whole frames on disk
  }
  void saveState(StateWriter& out) const override {
    out.section("H5MD");
    out.put(std::uint64_t(h5_->frames()));
  }
  void loadState(StateReader& in) override {
    in.section("H5MD");
    h5_.emplace(path_, birds_, H5mdInfo{}.group, std::size_t(in.get<std::uint64_t>()));
  }
  void finish(const RunContext&) override { h5_->close(); }

 private:
  long every_;
  std::filesystem::path path_;
  std::size_t birds_;
  std::optional<H5mdWriter> h5_;
};

}  // namespace

std::unique_ptr<RunOutput> makeTrajectoryOutput(const RunContext& run) {
  if (run.scene.output.trajectory_format == TrajectoryFormat::kH5md)
    return std::make_unique<H5mdTrajectoryOutput>(run);
  return std::make_unique<CsvTrajectoryOutput>(run);
}

}  // namespace flock2
