// final_state.csv: every bird at the end of the run, with what it saw.
#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

class FinalStateOutput final : public RunOutput {
 public:
  explicit FinalStateOutput(const RunContext&) {}
  void afterStep(const RunContext&, long) override {}
  void finish(const RunContext& run) override {
    FlockSnapshot state;
    run.flock.readState(state);
    CsvWriter out(run.options.out_dir / "final_state.csv",
                  {"bird", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "qw", "qx", "qy",
                   "qz", "wx_radps", "wy_radps", "wz_radps", "visible_birds", "boundary_active"});
    const auto boundary = run.instance.boundaryActive();
    const Neighbourhood& nb = run.flock.neighbourhood();
    for (std::size_t i = 0; i < state.size(); ++i) {
      const Vec3& p = state.position[i];
      const Vec3& v = state.velocity[i];
      const Quat& q = state.orientation[i];
      const Vec3& w = state.angular_velocity[i];
      out.row({double(i), p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), q.w(), q.x(), q.y(), q.z(),
               w.x(), w.y(), w.z(), nb.size() ? double(nb.visible[i]) : 0.0,
               boundary.empty() ? 0.0 : double(boundary[i])});
    }
  }
};

}  // namespace

std::unique_ptr<RunOutput> makeFinalStateOutput(const RunContext& run) {
  return std::make_unique<FinalStateOutput>(run);
}

}  // namespace flock2
