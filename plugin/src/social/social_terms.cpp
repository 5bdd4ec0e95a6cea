#include "flock2/social/social_terms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flock2 {

TurnDemand yawPitchOf(const Vec3& d) {
  const double n = d.norm();
  if (n == 0.0) return {};
  return {std::atan2(d.z(), d.x()), std::asin(std::clamp(d.y() / n, -1.0, 1.0))};
}

TurnDemand seenFrom(const Quat& q, const Vec3& world_direction) {
  return yawPitchOf(q.conjugate() * world_direction);
}

namespace {
TurnDemand scaled(TurnDemand d, double k) {
  return {k * d.yaw, k * d.pitch};
}
}  // namespace

TurnDemand avoidanceTerm(const Quat& q, const Vec3& to_nearest, double k_avoid, double floor,
                         AvoidFalloff falloff) {
  const double d = std::max(to_nearest.norm(), floor);
  const double weight = falloff == AvoidFalloff::kInverseSquare ? 1.0 / (d * d) : 1.0 / d;
  return scaled(seenFrom(q, to_nearest), -k_avoid * weight);
}

TurnDemand alignmentTerm(const Quat& q, const Vec3& mean_velocity, double k_align) {
  return scaled(seenFrom(q, mean_velocity), k_align);
}

TurnDemand cohesionTerm(const Quat& q, const Vec3& to_centroid, double k_cohesion) {
  return scaled(seenFrom(q, to_centroid), k_cohesion);
}

double boundaryWeight(int visible, double boundary_size, double k_bound) {
  if (!(boundary_size > 0) || visible >= boundary_size) return 0.0;
  return k_bound * (boundary_size - visible) / boundary_size;
}

TurnDemand boundaryTerm(const Quat& q, const Vec3& to_flock_centroid, int visible,
                        double boundary_size, double k_bound) {
  return boundaryTermAt(q, to_flock_centroid, boundaryWeight(visible, boundary_size, k_bound));
}

double centrality(const Vec3& unit_sum, int count) {
  return count > 0 ? std::min(1.0, unit_sum.norm() / count) : 1.0;
}

double centralityBoundaryWeight(double c, double k_bound, double floor) {
  if (!(c > floor)) return 0.0;
  const double x = (c - floor) / (1.0 - floor);
  return k_bound * x * x;
}

TurnDemand boundaryTermAt(const Quat& q, const Vec3& to_centre, double weight) {
  return weight == 0.0 ? TurnDemand{} : scaled(seenFrom(q, to_centre), weight);
}

TurnDemand altitudeTerm(const BodyFrame& frame, const Vec3& motion, double height, double depth,
                        double ground_band, double ground_strength, double ceiling_band,
                        double ceiling_strength) {
  double pitch = 0.0;  // positive = toward the sky
  if (ground_band > 0 && height < ground_band) {
    pitch += ground_strength * (1.0 - std::max(height, 0.0) / ground_band);
  }
  if (ceiling_band > 0 && depth < ceiling_band) {
    pitch -= ceiling_strength * (1.0 - std::max(depth, 0.0) / ceiling_band);
  }
  if (pitch == 0.0) return {};
  const Vec3 horizontal = motion.cross(kWorldUp);
  if (horizontal.squaredNorm() < 1e-12) return {};  // flying vertically: no horizontal axis
  return demandFromRotation(frame, pitch * horizontal.normalized());
}

TurnDemand onSphere(const TurnDemand& sum, bool wrap_yaw) {
  const double half_pi = 0.5 * kPi;
  return {wrap_yaw ? wrapAngle(sum.yaw) : sum.yaw, std::clamp(sum.pitch, -half_pi, half_pi)};
}

}  // namespace flock2
