// summary.csv: one row per finished run, written last, so its presence marks a finished run
// (flock2 sweep resumes on it). An analysis the scene did not ask for is NaN, written "NA".
#include <chrono>
#include <limits>

#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

constexpr double kNotRun = std::numeric_limits<double>::quiet_NaN();

// One column: its name and the value that fills it.
struct SummaryColumn {
  const char* name;
  double (*value)(const RunContext&);
};

const Scene& sc(const RunContext& r) {
  return r.scene;
}
const RunResult& res(const RunContext& r) {
  return *r.result;
}
bool spectral(const RunContext& r) {
  return sc(r).output.spectrum;
}
bool powers(const RunContext& r) {
  return sc(r).output.energy;
}

const SummaryColumn kSummaryColumns[] = {
    {"seed", [](const RunContext& r) { return double(sc(r).simulation.seed); }},
    {"birds", [](const RunContext& r) { return double(sc(r).birdCount()); }},
    {"steps", [](const RunContext& r) { return double(res(r).steps); }},
    {"spectral_events",
     [](const RunContext& r) { return spectral(r) ? double(res(r).spectral_events) : kNotRun; }},
    {"event_energy",
     [](const RunContext& r) { return spectral(r) ? res(r).event_energy : kNotRun; }},
    {"low_band_energy",
     [](const RunContext& r) { return spectral(r) ? res(r).low_band_energy : kNotRun; }},
    {"high_band_energy",
     [](const RunContext& r) { return spectral(r) ? res(r).high_band_energy : kNotRun; }},
    {"mean_speed_mps", [](const RunContext& r) { return res(r).last.mean_speed; }},
    {"polarization", [](const RunContext& r) { return res(r).last.polarization; }},
    {"largest_cluster_fraction",
     [](const RunContext& r) { return res(r).last.largest_cluster_fraction; }},
    {"subflocks", [](const RunContext& r) { return double(res(r).last.subflocks); }},
    {"mean_nn_distance_m", [](const RunContext& r) { return res(r).last.mean_nn_distance; }},
    {"extent_ratio_21", [](const RunContext& r) { return res(r).last.ratio21(); }},
    {"extent_ratio_31", [](const RunContext& r) { return res(r).last.ratio31(); }},
    {"boundary_fraction", [](const RunContext& r) { return res(r).last.boundary_fraction; }},
    {"P_mech_W", [](const RunContext& r) { return powers(r) ? res(r).energy.mech : kNotRun; }},
    {"P_turn_W", [](const RunContext& r) { return powers(r) ? res(r).energy.turn : kNotRun; }},
    {"induced_turn_W",
     [](const RunContext& r) { return powers(r) ? res(r).energy.induced_turn : kNotRun; }},
    {"obstacle_collisions",
     [](const RunContext& r) { return r.contacts ? double(res(r).obstacle_collisions) : kNotRun; }},
    {"catches",
     [](const RunContext& r) { return r.instance.hunter() ? double(res(r).catches) : kNotRun; }},
    {"wall_s",
     [](const RunContext& r) {
       return std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
     }},
};

class SummaryOutput final : public RunOutput {
 public:
  explicit SummaryOutput(const RunContext&) {}
  void afterStep(const RunContext&, long) override {}
  void finish(const RunContext& run) override {
    if (run.result->interrupted) return;  // a finished run only
    CsvWriter summary(run.options.out_dir / "summary.csv", summaryColumns());
    std::vector<double> row;
    for (const SummaryColumn& c : kSummaryColumns) row.push_back(c.value(run));
    summary.row(row);
  }
};

}  // namespace

const std::vector<std::string>& summaryColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c;
    for (const SummaryColumn& s : kSummaryColumns) c.emplace_back(s.name);
    return c;
  }();
  return columns;
}

std::unique_ptr<RunOutput> makeSummaryOutput(const RunContext& run) {
  return std::make_unique<SummaryOutput>(run);
}

}  // namespace flock2
