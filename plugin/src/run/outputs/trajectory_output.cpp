// trajectory.csv: every bird's position, velocity, orientation and angular velocity every
// output.trajectory_every steps from step 0.
#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

class TrajectoryOutput final : public RunOutput {
 public:
  explicit TrajectoryOutput(const RunContext& run)
      : every_(run.scene.output.trajectory_every),
        csv_(run.options.out_dir / "trajectory.csv",
             {"step", "time_s", "bird", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "qw",
              "qx", "qy", "qz", "wx_radps", "wy_radps", "wz_radps"}) {}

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

}  // namespace

std::unique_ptr<RunOutput> makeTrajectoryOutput(const RunContext& run) {
  return std::make_unique<TrajectoryOutput>(run);
}

}  // namespace flock2
