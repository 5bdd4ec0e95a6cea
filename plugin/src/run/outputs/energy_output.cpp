// energy.csv and energy_birds.csv: the flock means and each bird's means of the power terms over
// (settle_time, duration].
#include "flock2/analysis/energy.hpp"
#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

class EnergyOutput final : public RunOutput {
 public:
  explicit EnergyOutput(const RunContext& run) : meter_(run.flock.size()) {}

  void afterStep(const RunContext& run, long step) override {
    if (step > run.settle_steps) meter_.add(run.flock, run.dt);
  }
  void saveState(StateWriter& out) const override { meter_.saveState(out); }
  void loadState(StateReader& in) override { meter_.loadState(in); }
  void finish(const RunContext& run) override {
    std::vector<std::string> columns = {"bird"};
    for (const std::string& c : powerColumnNames()) columns.push_back(c);
    CsvWriter birds(run.options.out_dir / "energy_birds.csv", columns);
    for (std::size_t i = 0; i < meter_.birds(); ++i) {
      std::vector<double> row = {double(i)};
      const std::vector<double> v = powerValues(meter_.birdMean(i));
      row.insert(row.end(), v.begin(), v.end());
      birds.row(row);
    }
    CsvWriter mean(run.options.out_dir / "energy.csv", powerColumnNames());
    mean.row(powerValues(meter_.flockMean()));
    run.result->energy = meter_.flockMean();
    run.result->energy_samples = meter_.samples();
  }

 private:
  EnergyMeter meter_;
};

}  // namespace

std::unique_ptr<RunOutput> makeEnergyOutput(const RunContext& run) {
  return std::make_unique<EnergyOutput>(run);
}

}  // namespace flock2
