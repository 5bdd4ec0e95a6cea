#include "flock2/render/camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace flock2 {

Eigen::Matrix4d Camera::view() const {
  const Vec3 f = (target - position).normalized();
  Vec3 s = f.cross(up);
  if (s.squaredNorm() < 1e-12) s = f.unitOrthogonal();  // looking straight along up
  s.normalize();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(position);
  m(1, 3) = -u.dot(position);
  m(2, 3) = f.dot(position);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fov * kPi / 180.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  p(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector2d> Camera::project(const Vec3& point, int width, int height) const {
  const Eigen::Vector4d clip = projection(double(width) / height) * view() *
                               Eigen::Vector4d(point.x(), point.y(), point.z(), 1.0);
  if (clip.w() <= 0) return std::nullopt;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector2d((x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height);
}

}  // namespace flock2
