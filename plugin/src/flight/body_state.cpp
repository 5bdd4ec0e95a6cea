#include "flock2/flight/body_state.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace flock2 {

double wrapAngle(double radians) {
  constexpr double kTwoPi = 2.0 * kPi;
  double wrapped = std::remainder(radians, kTwoPi);  // in [-pi, pi]
  if (wrapped <= -kPi) wrapped += kTwoPi;
  return wrapped;
}

double headingOf(const Vec3& direction) {
  return std::atan2(direction.z(), direction.x());
}

double pathAngleOf(const Vec3& direction) {
  const double n = direction.norm();
  if (n == 0.0) return 0.0;
  return std::asin(std::clamp(direction.y() / n, -1.0, 1.0));
}

double bankAngleOf(const BodyFrame& frame) {
  // Reference axes: the level side axis S0 = normalize(F x y) and U0 = S0 x F.
  const Vec3 s0 = frame.forward.cross(kWorldUp);
  if (s0.squaredNorm() < 1e-12) return 0.0;  // nose vertical: bank undefined
  const Vec3 s0n = s0.normalized();
  const Vec3 u0 = s0n.cross(frame.forward);
  // Right wing down means the up axis leans toward +S0.
  return std::atan2(frame.up.dot(s0n), frame.up.dot(u0));
}

Quat levelOrientation(const Vec3& forward) {
  const Vec3 f = forward.normalized();
  Vec3 s = f.cross(kWorldUp);
  assert(s.squaredNorm() > 1e-12 && "levelOrientation: forward must not be vertical");
  s.normalize();
  const Vec3 u = s.cross(f);
  Mat3 r;
  r.col(0) = f;
  r.col(1) = u;
  r.col(2) = s;
  return Quat(r).normalized();
}

}  // namespace flock2

namespace flock2 {

Quat levelOrientationOr(const Vec3& forward, const Quat& fallback) {
  const double n = forward.norm();
  if (!(n > 0) || forward.cross(kWorldUp).norm() < 1e-6 * n) return fallback;
  return levelOrientation(forward);
}

}  // namespace flock2
