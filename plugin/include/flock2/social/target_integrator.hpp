#pragma once
// The integrating reading of the paper's orientation targets (the author's program): the summed
// social terms are increments of an absolute heading and pitch target, not the demand itself.

#include <cmath>
#include <limits>

#include "flock2/flight/attitude_controller.hpp"
#include "flock2/flight/body_state.hpp"

namespace flock2 {

/// How the summed social terms T (paper eq. 15) become the turn demand the bird flies.
enum class TargetReading {
  /// Paper eqs. 17-19 read literally: T is the demand, the path turns at T / k_r.
  kLiteral,
  /// The author's program (docs/design.md, "The author's program"): every substep T is added to
  /// an absolute heading target and a leaky pitch target; the demand is the target's offset from
  /// the bird's heading, so a constant T keeps turning the target until T itself is zero.
  kIntegrating,
};

/// Settings of the integrating reading.
struct TargetIntegratorParams {
  /// The substep T is an increment per [s]: increments are scaled by dt / target_step so the
  /// reading does not change with dt. The author's program adds T once per 5 ms step
  /// (Appendix A dt).
  double target_step = 0.005;
  /// Time constant of the pitch target's decay toward level [s]. The author's pitch_decay 0.95
  /// per 5 ms step: -0.005 / ln 0.95 = 0.0975 s.
  double pitch_decay_time = 0.0975;
  /// Time constant of the heading target's decay toward the bird's heading [s]; 0 = none (the
  /// author's program: the heading target never decays). Ours, a named option: a leak damps the
  /// alignment loop, zeta = (1/heading_decay_time + 1/k_r) / (2 sqrt(k_align / (target_step
  /// k_r))), without slowing the increments as a longer target_step does; a constant increment c
  /// then holds the target c (dt / target_step) / (1 - exp(-dt / heading_decay_time)) ahead.
  double heading_decay_time = 0.0;
  /// The heading target is kept within this of the bird's heading [rad], so a demand the body
  /// cannot follow does not wind up (ours: 90 degrees; the author's kinematic turn never lags
  /// far enough to need it).
  double max_heading_error = 0.5 * kPi;
  /// The heading target's new lead over the heading is its last lead plus the increment, held
  /// to +-max_heading_error, instead of (the author's sum) the wrapped sum: a bird whose target
  /// already leads by 90 degrees and gains more than 90 degrees no longer lands on the other
  /// side. Ours, the default since stop 26 (false = the author's sum, whose kinematic turn never
  /// lags 90 degrees, so its wrap never aliases); the scene key social.saturating_target.
  /// Flock2Perception refuses it off with SocialParams::align_turn_commit, whose unwrapped
  /// bearings the wrap would undo. Always so with a heading leak.
  bool saturating_sum = true;
  double pitch_min = -40.0 * 3.14159265358979323846 / 180;  ///< [rad], the author's pitch_min
  double pitch_max = 20.0 * 3.14159265358979323846 / 180;   ///< [rad], the author's pitch_max

  /// True when the heading target's sum saturates: saturating_sum, or any heading leak.
  bool saturates() const { return saturating_sum || heading_decay_time > 0; }
};

/// One bird's targets. The heading target is NaN until the first substep sets it to the bird's
/// heading.
struct TargetState {
  double heading = std::numeric_limits<double>::quiet_NaN();  ///< world heading target [rad]
  double pitch = 0.0;  ///< flight-path angle target [rad], above the horizon positive
};

/// One substep of the integrating reading for a bird flying along `motion` (unit) with body
/// `frame`: adds `increment` (T, scaled by dt / target_step) to `state`, decays and limits the
/// pitch target (and the heading target, if heading_decay_time > 0), holds the heading target
/// within max_heading_error, and returns the demand: the
/// heading error as a rotation about the vertical, plus the pitch target about the body side.
/// The attitude controller adds its levelling demand -level_gain * gamma / k_r, so with
/// level_gain 1 the path pitches at (pitch target - gamma) / k_r.
TurnDemand integrateTargets(TargetState& state, const BodyFrame& frame, const Vec3& motion,
                            const TurnDemand& increment, const TargetIntegratorParams& params,
                            double dt);

}  // namespace flock2
