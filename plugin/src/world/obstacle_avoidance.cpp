#include "flock2/world/obstacle_avoidance.hpp"

#include <cassert>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flock2/social/social_terms.hpp"

namespace flock2 {

ObstacleAvoidance::ObstacleAvoidance(const ObstacleField& field, const ObstacleAvoidanceParams& p)
    : field_(field), params_(p) {
  if (!(p.look_ahead > 0)) throw std::invalid_argument("obstacle look_ahead must be > 0 m");
  if (!(p.strength >= 0)) throw std::invalid_argument("obstacle strength must be >= 0");
  if (!(p.ray_angle >= 0 && p.ray_angle < 0.5 * kPi)) {
    throw std::invalid_argument("obstacle ray_angle must be in [0, 90) degrees");
  }
}

void ObstacleAvoidance::resize(std::size_t birds) {
  sight_.resize(birds, params_.look_ahead);
}

void ObstacleAvoidance::addDemands(const SubstepView& view, std::span<TurnDemand> demands) {
  const FlockSnapshot& s = view.snapshot;
  const std::int64_t n = std::int64_t(s.size());
  assert(sight_.size() == s.size() && "ObstacleAvoidance::resize() was not called");
  const double L = params_.look_ahead;
  const double ca = std::cos(params_.ray_angle), sa = std::sin(params_.ray_angle);

#pragma omp parallel for num_threads(view.threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    sight_[i] = L;
    const Vec3& pos = s.position[i];
    if (!field_.anyWithin(pos, L)) continue;
    const BodyFrame frame = BodyFrame::of(s.orientation[i]);
    const Vec3 motion = motionDirection(s.velocity[i], frame);
    // The fan: along the motion, and tilted toward the body's side and up axes.
    Vec3 side = frame.side - frame.side.dot(motion) * motion;
    if (side.squaredNorm() < 1e-12) side = motion.unitOrthogonal();
    side.normalize();
    const Vec3 up = side.cross(motion);
    const Vec3 rays[5] = {motion, ca * motion + sa * side, ca * motion - sa * side,
                          ca * motion + sa * up, ca * motion - sa * up};
    std::optional<ObstacleHit> nearest;
    for (const Vec3& r : rays) {
      const auto hit = field_.castRay(pos, pos + L * r);
      if (hit && (!nearest || hit->distance < nearest->distance)) nearest = hit;
    }
    if (!nearest) continue;
    sight_[i] = nearest->distance;
    const Vec3& normal = nearest->normal;
    Vec3 along = motion - motion.dot(normal) * normal;  // slide along the surface
    if (along.squaredNorm() < 1e-2) {                   // head-on: turn right (or up)
      along = side - side.dot(normal) * normal;
      if (along.squaredNorm() < 1e-6) along = up - up.dot(normal) * normal;
    }
    const Vec3 escape = along.normalized() + normal;
    const double weight = params_.strength * (1.0 - nearest->distance / L);
    const TurnDemand t = seenFrom(s.orientation[i], escape);
    demands[i].yaw += weight * t.yaw;
    demands[i].pitch += weight * t.pitch;
  }
}

}  // namespace flock2
