#include "flock2/analysis/flock_order.hpp"

#include <cassert>
#include <cmath>

namespace flock2 {

FlockOrder measureOrder(std::span<const Vec3> velocities, std::span<const Vec3> positions) {
  assert(positions.empty() || positions.size() == velocities.size());
  FlockOrder o;
  const std::size_t n = velocities.size();
  if (n == 0) return o;
  Vec3 headings = Vec3::Zero();
  for (const Vec3& v : velocities) {
    const double s = v.norm();
    o.mean_velocity += v;
    o.mean_speed += s;
    if (s > 0) headings += v / s;
  }
  o.mean_velocity /= double(n);
  o.mean_speed /= double(n);
  o.polarization = headings.norm() / double(n);
  double var = 0;
  for (const Vec3& v : velocities) var += (v.norm() - o.mean_speed) * (v.norm() - o.mean_speed);
  o.speed_spread = std::sqrt(var / double(n));
  if (positions.empty()) return o;

  // Milling: the mean of r^ x v^ about the centroid.
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : positions) centroid += p;
  centroid /= double(n);
  Vec3 turning = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 r = positions[i] - centroid;
    const double rn = r.norm(), s = velocities[i].norm();
    if (rn > 0 && s > 0) turning += (r / rn).cross(velocities[i] / s);
  }
  o.milling = turning.norm() / double(n);
  return o;
}

}  // namespace flock2
