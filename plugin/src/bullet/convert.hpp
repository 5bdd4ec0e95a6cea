#pragma once
// Conversions between Bullet's single-precision types and the model's Eigen types.

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include "flock2/flight/body_state.hpp"

namespace flock2::detail {

inline Vec3 toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
inline Quat toEigen(const btQuaternion& q) {
  return Quat(q.w(), q.x(), q.y(), q.z());
}
inline btVector3 toBullet(const Vec3& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
inline btQuaternion toBullet(const Quat& q) {
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}

}  // namespace flock2::detail
