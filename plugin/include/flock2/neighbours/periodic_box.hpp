#pragma once
// The world's horizontal wrap-around: a box whose x and/or z faces are identified.

#include <cmath>

#include "flock2/flight/body_state.hpp"

namespace flock2 {

/// Horizontal wrap-around (paper section 3: "wrap-around conditions horizontally"). A bird
/// leaving through one wrapped face re-enters through the opposite one, and distances and
/// directions between birds use the nearest periodic image.
struct PeriodicBox {
  Vec3 min{-100.0, 0.0, -100.0};  ///< [m]; only x and z are used for wrapping
  Vec3 max{100.0, 150.0, 100.0};  ///< [m]
  bool wrap_x = false;
  bool wrap_z = false;

  double lengthX() const { return max.x() - min.x(); }
  double lengthZ() const { return max.z() - min.z(); }
  bool wraps() const { return wrap_x || wrap_z; }

  /// The displacement from `from` to `to` through the nearest periodic image [m].
  Vec3 displacement(const Vec3& from, const Vec3& to) const {
    Vec3 d = to - from;
    // Up to half a length (inclusive) this image is the nearest; beyond it, the nearest
    // multiple of the length is removed. For |d| < 1.5 lengths (any two points inside the box)
    // that is wrapComponent(), the branch-free form the neighbour search uses.
    if (wrap_x && std::abs(d.x()) > 0.5 * lengthX()) {
      d.x() -= lengthX() * std::round(d.x() / lengthX());
    }
    if (wrap_z && std::abs(d.z()) > 0.5 * lengthZ()) {
      d.z() -= lengthZ() * std::round(d.z() / lengthZ());
    }
    return d;
  }

  /// One wrapped component of a displacement `d` with |d| < 1.5 `length` [m], equal to what
  /// displacement() gives for it (branch-free, so loops over candidates vectorise).
  static double wrapComponent(double d, double length) {
    const double half = 0.5 * length;
    return d - (d > half ? length : 0.0) + (d < -half ? length : 0.0);
  }

  /// `p` mapped into the box along the wrapped axes (other axes unchanged) [m].
  Vec3 wrapped(Vec3 p) const {
    if (wrap_x) p.x() = min.x() + positiveModulo(p.x() - min.x(), lengthX());
    if (wrap_z) p.z() = min.z() + positiveModulo(p.z() - min.z(), lengthZ());
    return p;
  }

 private:
  static double positiveModulo(double a, double m) {
    double r = std::fmod(a, m);
    if (r < 0) r += m;
    return r >= m ? 0.0 : r;
  }
};

}  // namespace flock2
