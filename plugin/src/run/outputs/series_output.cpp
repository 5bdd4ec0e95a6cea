// series.csv: one SeriesRow every output.series_interval from t = 0, flushed row by row.
#include <algorithm>
#include <cmath>

#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"
#include "series_row.hpp"

namespace flock2 {
namespace {

class SeriesOutput final : public RunOutput {
 public:
  explicit SeriesOutput(const RunContext& run)
      : row_(run),
        every_(std::max(1L, std::lround(run.scene.output.series_interval / run.dt))),
        csv_(run.options.out_dir / "series.csv", row_.columns(), run.resumeAt("series.csv")) {}

  void afterStep(const RunContext& run, long step) override {
    if (step % every_ != 0) return;
    run.result->last = row_.measure(run, step);
    csv_.row(row_.row());
    csv_.flush();
  }
  void flush() override { csv_.flush(); }

 private:
  SeriesRow row_;
  long every_;
  CsvWriter csv_;
};

}  // namespace

std::unique_ptr<RunOutput> makeSeriesOutput(const RunContext& run) {
  return std::make_unique<SeriesOutput>(run);
}

}  // namespace flock2
