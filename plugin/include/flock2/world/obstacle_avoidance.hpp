#pragma once
// Obstacle avoidance: a perception term of the paper's form (a yaw/pitch turn demand) away from
// what a bird sees ahead.

#include <cstdint>
#include <span>
#include <vector>

#include "flock2/social/perception_interfaces.hpp"
#include "flock2/world/obstacle_field.hpp"

namespace flock2 {

/// Parameters of obstacle avoidance. Ours (the paper has no obstacles, section 5).
struct ObstacleAvoidanceParams {
  /// Look-ahead L [m]: how far ahead a bird sees obstacles. 20 m is 2 s at the 10 m/s cruise, and
  /// about twice the 9 m radius of a 90 degree turn at the 64 degree bank the flight model reaches.
  double look_ahead = 20.0;
  /// Half-angle of the ray fan [rad]: one ray along the motion, four at this angle to it (left,
  /// right, up, down), all inside the field of view. Ours: 25 degrees.
  double ray_angle = 0.4363323129985824;
  /// k_obstacle (dimensionless, the paper's term form): the demand is k (1 - d/L) times the
  /// yaw and pitch [rad] to the escape direction of the nearest hit at distance d.
  double strength = 1.0;
};

/// Adds, for each bird with an obstacle ahead, k (1 - d/L) times the yaw and pitch of the escape
/// direction: the motion with its component into the surface removed, plus the surface normal
/// (45 degrees off the surface; a head-on approach turns to the bird's right). Rays ignore the
/// periodic wrap: an obstacle across a wrapped face is seen once the bird has crossed.
class ObstacleAvoidance final : public TurnDemandTerm {
 public:
  /// `field` (not owned) must outlive the term. Throws std::invalid_argument for L <= 0,
  /// strength < 0 or a ray angle outside [0, 90) degrees.
  ObstacleAvoidance(const ObstacleField& field, const ObstacleAvoidanceParams& params);

  void resize(std::size_t birds) override;
  void addDemands(const SubstepView& view, std::span<TurnDemand> demands) override;

  /// Distance of each bird's nearest hit in the last substep [m], or L when it saw nothing.
  std::span<const double> sightDistance() const { return sight_; }
  const ObstacleAvoidanceParams& params() const { return params_; }

 private:
  const ObstacleField& field_;
  ObstacleAvoidanceParams params_;
  std::vector<double> sight_;
};

}  // namespace flock2
