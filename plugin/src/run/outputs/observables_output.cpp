// observables.csv: the field observables of the flock (observableColumns()) every
// output.observables_interval from settle_time on.
#include <cmath>

#include "flock2/analysis/field_observables.hpp"
#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

class ObservablesOutput final : public RunOutput {
 public:
  explicit ObservablesOutput(const RunContext& run)
      : every_(std::max(1L, std::lround(run.scene.output.observables_interval / run.dt))),
        field_(observablesParams(run.scene)),
        csv_(run.options.out_dir / "observables.csv", observableColumns(),
             run.resumeAt("observables.csv")) {}

  void afterStep(const RunContext& run, long step) override {
    if (step == 0 || step < run.settle_steps || step % every_ != 0) return;
    const FlockSnapshot& state = run.state(step);
    csv_.row(observableValues(step * run.dt, measureField(state.position, state.velocity,
                                                          run.scene.periodicBox(), field_)));
    csv_.flush();
  }
  void flush() override { csv_.flush(); }
  void finish(const RunContext&) override { csv_.close(); }

 private:
  long every_;
  FieldParams field_;
  CsvWriter csv_;
};

}  // namespace

FieldParams observablesParams(const Scene& scene) {
  FieldParams field;
  field.link_distance = scene.output.cluster_distance;
  field.min_subflock = int(scene.output.min_subflock);
  field.gravity = Vec3(0, -scene.world.gravity, 0);
  return field;
}

std::unique_ptr<RunOutput> makeObservablesOutput(const RunContext& run) {
  return std::make_unique<ObservablesOutput>(run);
}

}  // namespace flock2
