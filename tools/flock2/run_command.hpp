#pragma once
// `flock2 run SCENE`: run a scene headless and write its outputs.

#include <string>
#include <vector>

namespace flock2::cli {

/// Options of the run subcommand.
struct RunCommandOptions {
  std::string scene;              ///< scene file
  std::vector<std::string> sets;  ///< --set key=value overrides
  long long seed = -1;            ///< --seed; -1 keeps the scene's
  std::string out;                ///< --out; default out/<scene name>
  int threads = 0;                ///< --threads; 0 = all cores
  bool quiet = false;             ///< no progress line
  double dbvt_margin = 0.5;       ///< --dbvt-margin [m]
  std::string resume;             ///< --resume DIR: continue the run in DIR from its checkpoint
  double until = 0;               ///< --until T: stop at simulated time T with a checkpoint [s]
  // flock2 render: frames of the run, then an MP4 through ffmpeg (when installed).
  bool render = false;               ///< the render subcommand: output.render on
  double fps = 0;                    ///< --fps; 0 keeps [render] fps
  std::string size;                  ///< --size WxH; empty keeps [render] width and height
  double frame = -1;                 ///< --frame T: run to T and write one still instead [s]
  std::string camera, colour, look;  ///< --camera, --colour, --look; empty keeps [render]'s
};

/// Loads, runs and reports. Returns the exit code: 0 done, 2 bad scene or options, 1 failure.
int runCommand(const RunCommandOptions& options);

}  // namespace flock2::cli
