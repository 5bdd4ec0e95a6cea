#pragma once
// One row of series.csv: the time, the flock's metrics (FlockMeter) and the columns of the
// scene's flocks, obstacles and predators (worldSeriesColumns()), measured from a run's state.
// series.csv writes one every output.series_interval; SceneRun::seriesRow() measures one on
// demand.

#include <memory>
#include <string>
#include <vector>

#include "../run_output.hpp"
#include "flock2/analysis/flock_metrics.hpp"

namespace flock2 {

/// One group of series columns beside the flock's metrics: its values of one row, in the order
/// of its names in worldSeriesColumns().
class SeriesColumnGroup {
 public:
  virtual ~SeriesColumnGroup() = default;
  /// Appends this group's values of the row at `step` (`perceived`: a substep has run).
  virtual void fill(const RunContext& run, const FlockSnapshot& state, bool perceived,
                    std::vector<double>& row) = 0;
};

/// Measures rows of series.csv. Made at the spawn (step 0): the collision columns keep each
/// flock's starting velocity and the approach axis from it.
class SeriesRow {
 public:
  explicit SeriesRow(const RunContext& run);
  ~SeriesRow();
  SeriesRow(const SeriesRow&) = delete;
  SeriesRow& operator=(const SeriesRow&) = delete;

  /// seriesColumns() then worldSeriesColumns() of the run's scene.
  const std::vector<std::string>& columns() const { return columns_; }
  /// Measures the row of the state after `step` into row() and returns the flock's metrics.
  /// Changes nothing in the run.
  FlockMetrics measure(const RunContext& run, long step);
  /// The row last measured, one value per column.
  const std::vector<double>& row() const { return row_; }

 private:
  static MetricsParams metricsParams(const Scene& scene);

  FlockMeter meter_;
  std::vector<std::string> columns_;
  std::vector<std::unique_ptr<SeriesColumnGroup>> groups_;
  std::vector<double> row_;
};

}  // namespace flock2
