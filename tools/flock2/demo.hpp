#pragma once
// `flock2 demo`: a few birds flown through scripted turns, printed as a table.

namespace flock2::cli {

/// Options of the demo subcommand.
struct DemoOptions {
  double duration = 12.0;  ///< simulated time [s]
  double dt = 0.005;       ///< substep [s] (Appendix A: 5 ms)
  double every = 0.5;      ///< table row interval [s]
};

/// Flies three birds (straight; 90 degrees right and back; a 180 degree turn) and prints time,
/// speed, height, bank angle and power per bird. Returns the process exit code.
int runDemo(const DemoOptions& options);

}  // namespace flock2::cli
