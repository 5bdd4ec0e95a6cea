#pragma once
// What stereo photography measured of real starling flocks, to hold a simulated flock against.

#include <span>

namespace flock2 {

/// One published field value and the range a simulated flock is judged against.
struct FieldReference {
  const char* observable;  ///< what is compared, with its unit
  /// The column of observables.csv it is compared with, or one of the run-level values of
  /// `flock2 analyze`: "xi_velocity_slope", "xi_speed_slope" (fits of xi against L),
  /// "propagation_speed_mps" (ranked turning times), "kymograph_speed_mps".
  const char* column;
  double low, high;       ///< the judged range, in the column's unit
  bool fold;              ///< compare min(x, 180 - x): an angle to an axis that has no sign
  const char* published;  ///< the published value, as the paper gives it
  const char* source;     ///< paper, and table or figure
  /// How the range was made and how far this project could check the value against the paper
  /// itself: "abstract" (read), "secondary" (a compilation quoting the paper, not checked here
  /// against the full text), "project target" (the project's own targets; docs/design.md,
  /// "Acceptance targets").
  const char* basis;
};

/// The field values of Ballerini et al. 2008 (Anim. Behav. 76:201-215), Cavagna et al. 2010
/// (PNAS 107:11865-11870) and Attanasi et al. 2014 (Nat. Phys. 10:691-696).
std::span<const FieldReference> fieldReferences();

}  // namespace flock2
