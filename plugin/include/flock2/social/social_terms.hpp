#pragma once
// The paper's social orientation terms as pure functions (sections 2.4-2.6, eqs. 3-15).

#include "flock2/flight/attitude_controller.hpp"
#include "flock2/flight/body_state.hpp"
#include "flock2/social/social_params.hpp"

namespace flock2 {

/// Yaw and pitch [rad] of a direction given in the bird's local frame (x forward, y up, z
/// right): yaw = atan2(z, x), pitch = asin(y / |d|) with the argument clamped to [-1, 1]
/// (paper Fig. 2). The zero vector gives (0, 0).
TurnDemand yawPitchOf(const Vec3& local_direction);

/// Yaw and pitch of a world direction seen from a bird with orientation `q` (d Q^-1).
TurnDemand seenFrom(const Quat& q, const Vec3& world_direction);

/// Avoidance (eqs. 3-5): away from the nearest visible bird at world displacement
/// `to_nearest`, weighted k_avoid / max(d, floor) [d, floor in m], or k_avoid / max(d, floor)^2
/// under AvoidFalloff::kInverseSquare.
TurnDemand avoidanceTerm(const Quat& q, const Vec3& to_nearest, double k_avoid, double floor,
                         AvoidFalloff falloff = AvoidFalloff::kInverse);

/// Alignment (eqs. 6-8): toward the neighbours' mean velocity `mean_velocity`.
TurnDemand alignmentTerm(const Quat& q, const Vec3& mean_velocity, double k_align);

/// Cohesion (eqs. 9-11): toward the neighbours' centroid, `to_centroid` from the bird.
TurnDemand cohesionTerm(const Quat& q, const Vec3& to_centroid, double k_cohesion);

/// Strength of the peripheral boundary term (eqs. 12-14): k_bound (B - n_i) / B for n_i < B,
/// 0 for n_i >= B; full k_bound with no visible bird; 0 when B = 0 (term off).
double boundaryWeight(int visible, double boundary_size, double k_bound);

/// Centrality of a bird (Hildenbrandt et al. 2010): the length of the mean of the unit vectors
/// to its `count` nearest neighbours, from their sum `unit_sum`: about 0 inside a uniform flock,
/// 1 with every neighbour on one side, and 1 for a bird that sees none.
double centrality(const Vec3& unit_sum, int count);

/// Strength of the boundary term under the centrality reading: k_bound ((C - floor)/(1 - floor))^2
/// for C > floor, else 0 (floor in [0, 1); 0 gives k_bound C^2).
double centralityBoundaryWeight(double centrality, double k_bound, double floor = 0.0);

/// The boundary turn toward `to_centre` (from the bird) at strength `weight`.
TurnDemand boundaryTermAt(const Quat& q, const Vec3& to_centre, double weight);

/// Peripheral boundary term: toward the flock centroid, `to_flock_centroid` from the bird.
TurnDemand boundaryTerm(const Quat& q, const Vec3& to_flock_centroid, int visible,
                        double boundary_size, double k_bound);

/// Ground and ceiling bands: a pitch demand about the horizontal (world frame, so it means up
/// or down whatever the bank) of ground_strength (1 - h/band) within `ground_band` above the
/// ground and -ceiling_strength (1 - h/band) within `ceiling_band` under the ceiling.
TurnDemand altitudeTerm(const BodyFrame& frame, const Vec3& motion_direction,
                        double height_above_ground, double depth_below_ceiling, double ground_band,
                        double ground_strength, double ceiling_band, double ceiling_strength);

/// The summed terms on the sphere (eq. 15): the yaw sum wraps into (-pi, pi], the pitch sum is
/// held to [-pi/2, pi/2]. With `wrap_yaw` false the yaw is left as it is (the turn commit's
/// increments, SocialParams::align_turn_commit, may pass +-pi on purpose).
TurnDemand onSphere(const TurnDemand& sum, bool wrap_yaw = true);

}  // namespace flock2
