#pragma once
// `flock2 analyze RUN_DIR`: the field observables of a run, beside real starling flocks.

#include <string>
#include <vector>

namespace flock2::cli {

/// Options of the analyze subcommand.
struct AnalyzeOptions {
  std::string run_dir;       ///< a folder `flock2 run` wrote
  std::string out;           ///< --out; default RUN_DIR/analysis
  std::vector<double> at;    ///< --at: snapshot times [s]; empty: every `every` s of the window
  double every = 1.0;        ///< --every: snapshot interval [s]
  double from = -1;          ///< --from: window start [s]; -1: the scene's settle_time
  double to = -1;            ///< --to: window end [s]; -1: the run's end
  std::string turn;          ///< --turn A:B: the turn window [s]; empty: found (turn_length)
  double turn_length = 3.0;  ///< --turn-length: length of the window searched for [s]
  double min_turn = 20.0;    ///< --min-turn: a turn of less than this is not judged [deg]
  int event_min = 50;        ///< --event-min: splits and merges count parts of this many birds
  int bins = 20;             ///< --bins: kymograph bins along its axis
  /// --kymograph-axis: "long" (the flock's long axis) or "velocity" (its mean velocity)
  std::string kymograph_axis = "long";
  bool quiet = false;  ///< no progress line
};

/// Reads the run, measures, writes the tables and figures. Exit code 0, 2 (bad input), 1.
int runAnalyze(const AnalyzeOptions& options);

}  // namespace flock2::cli
