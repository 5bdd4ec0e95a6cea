#include "run_outputs.hpp"

namespace flock2 {

std::vector<std::unique_ptr<RunOutput>> makeRunOutputs(const RunContext& run) {
  const Scene& s = run.scene;
  std::vector<std::unique_ptr<RunOutput>> outputs;
  // Per step, in this order: the analyses that sample every step, then the periodic files.
  if (s.output.energy) outputs.push_back(makeEnergyOutput(run));
  if (s.output.spectrum) outputs.push_back(makeSpectrumOutput(run));
  outputs.push_back(makeSeriesOutput(run));
  if (!s.predators.empty()) outputs.push_back(makePredatorOutput(run));
  if (s.output.render || run.options.still) outputs.push_back(makeFramesOutput(run));
  if (s.output.trajectory_every > 0) outputs.push_back(makeTrajectoryOutput(run));
  if (s.output.observables) outputs.push_back(makeObservablesOutput(run));
  if (s.output.final_state) outputs.push_back(makeFinalStateOutput(run));
  outputs.push_back(makeSummaryOutput(run));  // last: it reads what the others measured
  return outputs;
}

}  // namespace flock2
