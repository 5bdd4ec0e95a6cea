#pragma once
// Strengths of the paper's social terms and of the altitude bands. Defaults: Appendix A.

#include "flock2/social/target_integrator.hpp"

namespace flock2 {

/// Where the ground and the ceiling are, for the altitude bands [m, world y].
struct AltitudeLimits {
  double ground = 0.0;
  double ceiling = 150.0;
};

/// The point a peripheral bird turns toward (SocialParams::boundary_centroid).
enum class BoundaryCentroid {
  kFlock,       ///< the centroid of all birds of the flock (paper section 2.6)
  kVisible,     ///< the centroid of the n_i birds it sees within R
  kNeighbours,  ///< the centroid of its k nearest visible birds (the cohesion term's target)
};

/// The frame a bird measures its neighbours' bearings in (SocialParams::bearing_frame).
enum class BearingFrame {
  kBody,    ///< its body axes (forward F, up U): pitch bearings include the angle of attack
  kMotion,  ///< its direction of motion, wings level: yaw about the vertical, pitch from the path
  /// its body axes turned the shortest way (about the body side when there is no sideslip) until
  /// forward lies along the direction of motion: the body's roll kept, the angle of attack taken
  /// out of the pitch bearings
  kFlow,
  /// its body axes pitched nose-down about the body side by its angle of attack low-passed over
  /// SocialParams::trim_time: the steady angle of attack taken out of the pitch bearings, the
  /// body's roll and its fast pitching kept
  kTrimmed,
  /// a head held level (birds stabilise the head against the body's roll and pitch): facing the
  /// body's heading about the vertical, pitched to the flight-path angle, wings level (the
  /// body frame when the body points straight up or down)
  kHead,
};

/// How the avoidance weight falls with the distance d to the nearest bird
/// (SocialParams::avoid_falloff).
enum class AvoidFalloff {
  kInverse,        ///< k_avoid / max(d, floor), d in m (paper eqs. 4-5)
  kInverseSquare,  ///< k_avoid / max(d, floor)^2, d in m (the author's program)
};

/// How strongly a bird counts as peripheral (SocialParams::boundary_weight).
enum class BoundaryWeight {
  kCount,       ///< k_bound (B - n_i)/B while n_i < B (paper eq. 20)
  kCentrality,  ///< k_bound C^2, C = |mean unit vector to its k nearest| (Hildenbrandt 2010)
};

/// The social orientation terms (paper sections 2.4-2.6; docs/design.md, "Perception"). Each
/// term is a turn [rad] = strength * angle to its target as seen in the bird's frame; `targets`
/// says how their sum becomes the demand the bird turns at (demand / k_r). Strengths are
/// dimensionless unless noted.
struct SocialParams {
  /// k_avoid [m; m^2 under kInverseSquare], Appendix A: away from the nearest visible bird, x 1/d
  double avoid = 0.02;
  double align = 0.60;          ///< k_align, Appendix A: toward the neighbours' mean velocity
  double cohesion = 0.004;      ///< k_cohes, Appendix A: toward the neighbours' centroid
  double boundary = 0.10;       ///< k_bound, Appendix A: toward the flock centroid, x (B - n_i)/B
  double boundary_size = 20.0;  ///< B [birds], Appendix A; 0 turns the boundary term off
  /// tau_a [s]: the alignment term gains tau_a times its own rate of change, so a bird aligns
  /// with where the bearing to its neighbours' heading is going (a lead). Ours, the default
  /// since stop 25; 0 = off (the paper and the author's program). Under the integrating reading
  /// the alignment loop k_r psi'' + psi' + K psi = 0 (K = k_align / target_step) becomes k_r
  /// psi'' + (1 + K tau_a) psi' + K psi = 0, so zeta = (1 + K tau_a) / (2 sqrt(K k_r)): 0.175
  /// without, 0.70 at 25.5 ms for the defaults (chosen for zeta 0.70, not fitted to a field
  /// target). Unlike a heading leak it damps only the relative motion: a flock turning together,
  /// or a steady boundary pull, is not slowed (README, "The default's birds roll in a limit
  /// cycle"). Integrating reading only: the literal reading has no such loop and keeps eqs.
  /// 17-19.
  double align_lead_time = 0.0255;
  /// A bird whose neighbours' mean heading lies behind it (more than 90 degrees off) keeps the
  /// side of its last alignment bearing while that heading passes through its rear, until it
  /// lies more than 90 degrees past the tail (3 pi / 2 of turn): the alignment bearing is
  /// unwrapped against the last substep's, the summed increment's yaw is not wrapped, and the
  /// heading target's sum saturates at max_heading_error instead of wrapping (so a target 90
  /// degrees ahead stays there; the default since stop 26, which the commit needs: the scene
  /// refuses it with social.saturating_target = false). Off, the bearing's yaw flips from +pi
  /// to -pi as the heading crosses the tail. Ours, a named option; integrating reading only.
  bool align_turn_commit = false;
  /// The alignment lead differentiates the bearing to the neighbours' mean velocity measured
  /// from the direction of motion, wings level, instead of in bearing_frame: the body's own
  /// rotation by the attitude servo then does not feed the lead (docs/murmuration/readings.md,
  /// stop 27: at k_r 50 ms and dt 5 ms that feedback makes the flock's angular acceleration 12x
  /// rougher than without the lead). The term itself stays in bearing_frame. Ours, a named
  /// option (off); integrating reading only; needs align_lead_time > 0 (the scene refuses it
  /// without); not with align_turn_commit, whose unwrapping tracks the term's own bearing.
  bool level_lead = false;
  /// Floor on d in the avoidance weight 1/d [m]. Ours: 0.2 m, a starling's body length, so a
  /// bird at or under one body length avoids at the strength it has at one body length.
  double avoid_floor = 0.2;
  /// Avoidance acts only when the nearest visible bird is closer than this [m]; 0 = at any
  /// distance (paper eqs. 4-5 as written). The author's program: safe_radius 2 m
  /// (docs/design.md, "The author's program").
  double avoid_radius = 0.0;
  /// How the avoidance weight falls with distance: 1/d (paper eqs. 4-5, the default) or 1/d^2
  /// (the author's program, whose weight is 1/clamp(d^2, 1 m^2, 100 m^2); with avoid_floor 1 m
  /// the two agree within R = 10 m). Both equal k_avoid at d = 1 m.
  AvoidFalloff avoid_falloff = AvoidFalloff::kInverse;
  /// Where the peripheral boundary term (paper eqs. 20-22) steers: the flock centroid C
  /// (the paper, the default) or the centroid of the birds this bird sees within R (ours, after
  /// Hildenbrandt 2010's local centrality; over three seeds it gathered fewer birds than C,
  /// docs/murmuration/readings.md).
  BoundaryCentroid boundary_centroid = BoundaryCentroid::kFlock;
  /// Which birds the boundary term acts on, and how hard: the paper's count of visible birds
  /// (n_i < B; at a field density of r1 ~ 1 m no bird inside a flock sees fewer than B = 20
  /// within R = 10 m, so the term acts only on stragglers), or, ours after StarDisplay's
  /// centrality-weighted cohesion, k_bound C^2 with C the length of the mean of the unit vectors
  /// to its k nearest visible birds (0 inside a uniform flock, 1 with every neighbour on one
  /// side; 1 for a bird that sees none), which finds the edge at any density.
  BoundaryWeight boundary_weight = BoundaryWeight::kCount;
  /// Where the terms' bearings are measured from. The author's program steers the velocity, so
  /// body and motion coincide there; with torque-driven birds the body flies nose-up by the
  /// angle of attack, a neighbour flying parallel appears that far below the body axis, and
  /// under the integrating reading those pitch increments add up to a downward flight-path
  /// target (docs/murmuration/readings.md: the default flock sinks 0.4 m/s). kMotion measures
  /// from the direction of motion, wings level, which is what the integrating targets (a
  /// heading about the vertical and a flight-path angle) are.
  BearingFrame bearing_frame = BearingFrame::kBody;
  /// Time constant of the low-pass of the angle of attack that bearing_frame kTrimmed pitches
  /// the body axes down by [s]. Ours (1 s: slower than the rolling of 3-4 Hz and the attitude
  /// servo, faster than the flock's sink of 0.4 m/s builds up; not fitted). Used by kTrimmed
  /// only (the scene refuses the key with another frame).
  double trim_time = 1.0;
  /// Under the centrality weight: the centrality below which a bird is not peripheral; the
  /// weight is k_bound ((C - floor) / (1 - floor))^2 above it. 0 = k_bound C^2 (Hildenbrandt
  /// 2010's weighting); their border threshold is C >= 0.35. Random neighbours give C about
  /// 1/sqrt(k) (0.38 for k = 7) inside a flock, so with 0 every bird is pulled a little.
  double centrality_floor = 0.0;
  /// A peripheral bird steers toward the centre only while the centre lies inside its field of
  /// view (within half of `field_of_view` of its body forward axis); a bird at the front of a
  /// flock, with the centre in its blind rear cone, flies on. Ours, a named option (off: the
  /// paper's term acts whatever the direction), after Hildenbrandt et al. 2010, whose cohesion
  /// ignores birds in the rear blind sector.
  bool boundary_in_view = false;
  /// The full field-of-view cone [rad] boundary_in_view uses; Scene sets it from [social] fov
  /// (Appendix A, 290 degrees), the same cone the neighbour search sees through.
  double field_of_view = 290.0 * 3.14159265358979323846 / 180;
  /// Height above the ground under which a bird pitches up [m]. Ours, as the author's
  /// bound_soften (20 m; docs/design.md, "The author's program").
  double ground_band = 20.0;
  /// Pitch-up demand at the ground, falling linearly to 0 at the top of the band [rad]. Ours.
  double ground_strength = 0.5;
  double ceiling_band = 20.0;     ///< depth under the ceiling where a bird pitches down [m]; ours
  double ceiling_strength = 0.5;  ///< pitch-down demand at the ceiling [rad]; ours
  /// How the summed terms become the demand (docs/design.md, "Reading the paper's perception
  /// equations"): the author's integrating targets (the default: the murmuration evidence,
  /// docs/murmuration/readings.md) or the literal reading of eqs. 17-19.
  TargetReading targets = TargetReading::kIntegrating;
  /// Perception (vision) delay in substeps: a bird acts on the social terms it formed this many
  /// substeps ago (neighbours' positions and velocities, and its own frame, as they were then).
  /// 0 = none (the paper's model). The paper cites 76 ms for the starling's visual reaction
  /// (section 2.7, Pomeroy 1977); the scene key social.perception_delay is in seconds.
  int perception_delay_steps = 0;
  TargetIntegratorParams integrator;  ///< used by TargetReading::kIntegrating

  /// True when the alignment term carries its lead: align_lead_time > 0 under the integrating
  /// reading.
  bool leadsAlignment() const {
    return align_lead_time > 0 && targets == TargetReading::kIntegrating;
  }
  /// True when the perception keeps each bird's last alignment bearing: a lead or a turn commit.
  bool tracksAlignment() const {
    return (align_lead_time > 0 || align_turn_commit) && targets == TargetReading::kIntegrating;
  }
};

}  // namespace flock2
