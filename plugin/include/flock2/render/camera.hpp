#pragma once
// A pinhole camera: where it is, what it looks at, and the projection to pixels.

#include <Eigen/Core>
#include <optional>

#include "flock2/flight/body_state.hpp"

namespace flock2 {

/// A perspective camera in world coordinates [m], y up.
struct Camera {
  Vec3 position{0.0, 60.0, -180.0};  ///< eye [m]
  Vec3 target{0.0, 50.0, 0.0};       ///< the point at the image centre [m]
  Vec3 up{0.0, 1.0, 0.0};            ///< the direction that is up in the image
  double fov = 50.0;                 ///< vertical field of view [deg]
  double near_plane = 0.5;           ///< [m]
  double far_plane = 3000.0;         ///< [m]

  /// World -> camera (OpenGL convention: the camera looks along its -z).
  Eigen::Matrix4d view() const;
  /// Camera -> clip space for an image of aspect width / height.
  Eigen::Matrix4d projection(double aspect) const;
  /// Where `point` lands in a width x height image: pixel coordinates, x to the right and y down
  /// from the top-left corner (pixel centres at +0.5); empty when it is behind the camera.
  std::optional<Eigen::Vector2d> project(const Vec3& point, int width, int height) const;
};

}  // namespace flock2
