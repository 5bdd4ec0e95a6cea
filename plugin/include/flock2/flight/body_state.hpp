#pragma once
// Rigid-body state of one bird and its body frame, in Eigen types (no Bullet types).

#include <Eigen/Geometry>

#include <numbers>

namespace flock2 {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

/// World "up" (y up, gravity along -y; docs/design.md, "Frames and units").
inline const Vec3 kWorldUp{0.0, 1.0, 0.0};

/// pi, and the one conversion between degrees (scene files, reports) and radians (the model).
inline constexpr double kPi = std::numbers::pi;
constexpr double radians(double degrees) {
  return degrees * (kPi / 180.0);
}
constexpr double degrees(double radians) {
  return radians * (180.0 / kPi);
}

/// The kinematic state of one bird at the start of a substep, world frame, SI units.
struct BodyState {
  Vec3 position = Vec3::Zero();          ///< centre of mass [m]
  Vec3 velocity = Vec3::Zero();          ///< [m/s]
  Quat orientation = Quat::Identity();   ///< body -> world rotation
  Vec3 angular_velocity = Vec3::Zero();  ///< world frame [rad/s]
};

/// The body axes in world coordinates: x forward (F), y up (U), z right/side (S), S = F x U.
struct BodyFrame {
  Vec3 forward;
  Vec3 up;
  Vec3 side;

  /// The frame of an orientation quaternion (paper eq. 16: F = <1,0,0>Q, U = <0,1,0>Q, S =
  /// <0,0,1>Q).
  static BodyFrame of(const Quat& q) {
    const Mat3 r = q.toRotationMatrix();
    return {r.col(0), r.col(1), r.col(2)};
  }
};

/// A bird's direction of motion: `velocity` [m/s] normalised, or the body's forward axis when
/// it is slower than 1e-6 m/s (the one fallback every stage uses).
inline Vec3 motionDirection(const Vec3& velocity, const BodyFrame& frame) {
  const double speed = velocity.norm();
  return speed > 1e-6 ? Vec3(velocity / speed) : frame.forward;
}

/// Wraps an angle into (-pi, pi] [rad].
double wrapAngle(double radians);

/// Heading of a direction in the horizontal plane [rad]: 0 along +x, positive toward +z (right
/// turn when flying along +x), matching the author's yaw = atan2(d_z, d_x) (docs/design.md,
/// "The author's program").
double headingOf(const Vec3& direction);

/// Flight-path angle of a direction [rad]: positive above the horizon.
double pathAngleOf(const Vec3& direction);

/// Bank angle of a body [rad]: roll of the up axis about the forward axis, positive with the
/// right wing down; measured against the vertical plane that contains the forward axis.
double bankAngleOf(const BodyFrame& frame);

/// Orientation whose forward axis is `forward` with wings level (up axis in the vertical plane).
/// `forward` must not be vertical.
Quat levelOrientation(const Vec3& forward);

/// levelOrientation(forward), or `fallback` when `forward` is (nearly) vertical or zero.
Quat levelOrientationOr(const Vec3& forward, const Quat& fallback);

}  // namespace flock2
