#include "flock2/analysis/flock_shape.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flock2 {

double angleDeg(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (na <= 0 || nb <= 0) return 0.0;
  // atan2 of |a x b| and a . b: accurate at 0 and 180 degrees too.
  return degrees(std::atan2(a.cross(b).norm(), a.dot(b)));
}

double axisAngleDeg(const Vec3& direction, const Vec3& axis) {
  const double a = angleDeg(direction, axis);
  return std::min(a, 180.0 - a);
}

FlockShape measureShape(std::span<const Vec3> positions, const Vec3& mean_velocity,
                        const Vec3& gravity) {
  FlockShape s;
  if (positions.empty()) return s;
  for (const Vec3& p : positions) s.centroid += p;
  s.centroid /= double(positions.size());
  Mat3 tensor = Mat3::Zero();
  for (const Vec3& p : positions) {
    const Vec3 d = p - s.centroid;
    tensor += d * d.transpose();
  }
  tensor /= double(positions.size());
  Eigen::SelfAdjointEigenSolver<Mat3> eig(tensor);  // eigenvalues ascending
  // Rounding leaves a flat flock a tiny positive smallest eigenvalue: below 1e-12 of the
  // largest it is no thickness at all (ratios 0, as documented).
  const double floor = 1e-12 * eig.eigenvalues()[2];
  for (int k = 0; k < 3; ++k) {
    const double lambda = eig.eigenvalues()[k];
    s.axis_length[k] = lambda > floor ? std::sqrt(5.0 * lambda) : 0.0;
    s.axis[k] = eig.eigenvectors().col(k);
  }
  if (s.axis_length[0] > 0) {
    s.ratio21 = s.axis_length[1] / s.axis_length[0];
    s.ratio31 = s.axis_length[2] / s.axis_length[0];
  }
  s.thin_axis_to_gravity_deg = axisAngleDeg(gravity, s.axis[0]);
  s.velocity_to_gravity_deg = angleDeg(mean_velocity, gravity);
  s.velocity_to_long_axis_deg = axisAngleDeg(mean_velocity, s.axis[2]);
  s.velocity_to_thin_axis_deg = axisAngleDeg(mean_velocity, s.axis[0]);
  return s;
}

}  // namespace flock2
