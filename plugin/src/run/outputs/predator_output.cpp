// predators.csv (each predator's position, speed, state, target and nearest bird at every series
// row) and catches.csv (one row per catch).
#include <cmath>
#include <limits>

#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

class PredatorOutput final : public RunOutput {
 public:
  explicit PredatorOutput(const RunContext& run)
      : every_(std::max(1L, std::lround(run.scene.output.series_interval / run.dt))),
        tracks_(run.options.out_dir / "predators.csv",
                {"time_s", "predator", "x_m", "y_m", "z_m", "speed_mps", "state", "target",
                 "nearest_bird_m"},
                run.resumeAt("predators.csv")),
        catches_(run.options.out_dir / "catches.csv", {"time_s", "predator", "bird"},
                 run.resumeAt("catches.csv")) {}

  void afterStep(const RunContext& run, long step) override {
    if (step % every_ != 0) return;
    const FlockSnapshot& birds = run.state(step);
    const PeriodicBox box = run.scene.periodicBox();
    const Hunter& hunter = *run.instance.hunter();
    run.instance.predators()->readState(predators_);
    for (std::size_t k = 0; k < predators_.size(); ++k) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3& p : birds.position)
        nearest = std::min(nearest, box.displacement(predators_.position[k], p).norm());
      const Vec3& x = predators_.position[k];
      tracks_.row({step * run.dt, double(k), x.x(), x.y(), x.z(), predators_.velocity[k].norm(),
                   double(hunter.state(k)), double(hunter.target(k)), nearest});
    }
    const auto caught = hunter.catches();
    for (; written_ < caught.size(); ++written_) {
      const Catch& c = caught[written_];
      catches_.row({c.time, double(c.predator), double(c.bird)});
    }
    flush();
  }
  void flush() override {
    tracks_.flush();
    catches_.flush();
  }
  void saveState(StateWriter& out) const override {
    out.section("PRED");
    out.put(std::uint64_t(written_));
  }
  void loadState(StateReader& in) override {
    in.section("PRED");
    written_ = std::size_t(in.get<std::uint64_t>());
  }
  void finish(const RunContext& run) override {
    run.result->catches = long(run.instance.hunter()->catches().size());
    run.result->strikes = run.instance.hunter()->strikes();
  }

 private:
  long every_;
  CsvWriter tracks_, catches_;
  FlockSnapshot predators_;
  std::size_t written_ = 0;
};

}  // namespace

std::unique_ptr<RunOutput> makePredatorOutput(const RunContext& run) {
  return std::make_unique<PredatorOutput>(run);
}

}  // namespace flock2
