#pragma once
// The outputs of a run, one per file of this folder; makeRunOutputs() (run_outputs.cpp)
// registers them.

#include <memory>

#include "../run_output.hpp"
#include "flock2/analysis/field_observables.hpp"

namespace flock2 {

std::unique_ptr<RunOutput> makeSeriesOutput(const RunContext& run);       // series.csv
std::unique_ptr<RunOutput> makePredatorOutput(const RunContext& run);     // predators, catches
std::unique_ptr<RunOutput> makeTrajectoryOutput(const RunContext& run);   // trajectory.csv
std::unique_ptr<RunOutput> makeObservablesOutput(const RunContext& run);  // observables.csv
std::unique_ptr<RunOutput> makeEnergyOutput(const RunContext& run);       // energy*.csv
std::unique_ptr<RunOutput> makeSpectrumOutput(const RunContext& run);     // spectrum, events
std::unique_ptr<RunOutput> makeFramesOutput(const RunContext& run);       // frames/, still.png
std::unique_ptr<RunOutput> makeFinalStateOutput(const RunContext& run);   // final_state.csv
std::unique_ptr<RunOutput> makeSummaryOutput(const RunContext& run);      // summary.csv

/// The settings observables.csv measures a scene's flock with: output.cluster_distance,
/// output.min_subflock and the scene's gravity.
FieldParams observablesParams(const Scene& scene);

}  // namespace flock2
