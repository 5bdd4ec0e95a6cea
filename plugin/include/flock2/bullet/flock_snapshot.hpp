#pragma once
// The state of every bird of a flock at the start of a substep, as contiguous arrays.

#include <cstddef>
#include <vector>

#include "flock2/flight/body_state.hpp"

namespace flock2 {

/// Structure of arrays of the bird states the flock read from Bullet at the start of the
/// current substep (the "gather" stage of docs/design.md, "One substep, as data"). Index i is
/// bird i of the flock.
struct FlockSnapshot {
  std::vector<Vec3> position;          ///< [m]
  std::vector<Vec3> velocity;          ///< [m/s]
  std::vector<Quat> orientation;       ///< body -> world
  std::vector<Vec3> angular_velocity;  ///< world frame [rad/s]

  std::size_t size() const { return position.size(); }
  /// Bird i's state as one struct.
  BodyState state(std::size_t i) const {
    return {position[i], velocity[i], orientation[i], angular_velocity[i]};
  }
  /// Grows every array to hold `n` birds (set-up only; the step never resizes).
  void resize(std::size_t n) {
    position.resize(n, Vec3::Zero());
    velocity.resize(n, Vec3::Zero());
    orientation.resize(n, Quat::Identity());
    angular_velocity.resize(n, Vec3::Zero());
  }
};

}  // namespace flock2
