#pragma once
// How ordered a flock's motion is: polarization, milling and the spread of speeds.

#include <span>

#include "flock2/flight/body_state.hpp"

namespace flock2 {

/// Order of a set of velocities.
struct FlockOrder {
  double polarization = 0;  ///< Phi = |sum of v_i / |v_i|| / N: 1 all parallel, ~1/sqrt(N) random
  Vec3 mean_velocity = Vec3::Zero();  ///< V = (1/N) sum v_i [m/s]
  double mean_speed = 0;              ///< (1/N) sum |v_i| [m/s]
  double speed_spread = 0;            ///< standard deviation of |v_i| [m/s]
  /// Milling m = |sum of r^_i x v^_i| / N, r^_i the unit vector from the centroid to bird i
  /// (Couzin et al. 2002, J. Theor. Biol. 218, the group's angular momentum): 1 a rotating
  /// mill, ~0 a translating flock; 0 when no positions were given.
  double milling = 0;
};

/// Order of `velocities` [m/s]; birds at rest count in N but add no direction. With
/// `positions` [m] (one per velocity, unwrapped into one image: a flock as wide as a periodic
/// box has no single image, and its centroid then depends on the unwrapping) the milling too;
/// a bird at the centroid, or at rest, counts in N but adds no direction to it.
FlockOrder measureOrder(std::span<const Vec3> velocities, std::span<const Vec3> positions = {});

}  // namespace flock2
