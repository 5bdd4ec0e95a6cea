#include "flock2/world/obstacle_field.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "../bullet/convert.hpp"

namespace flock2 {
namespace {

using detail::toBullet;
using detail::toEigen;

btTransform transformOf(const Pose& pose) {
  return btTransform(toBullet(pose.orientation.normalized()), toBullet(pose.position));
}

// Whether the segment from `a` to `b` meets the box [lo, hi] (slab test).
bool segmentMeetsBox(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Distance from `p` to the box [lo, hi] (0 inside).
double pointBoxDistance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

// Minimum distance from a point to the triangles a BVH reports in a box (local frame).
struct NearestTriangle : btTriangleCallback {
  Vec3 point;
  double best;
  void processTriangle(btVector3* t, int, int) override {
    best =
        std::min(best, pointTriangleDistance(point, toEigen(t[0]), toEigen(t[1]), toEigen(t[2])));
  }
};

}  // namespace

double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Closest point by the region of the triangle's plane that p projects into.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();  // vertex a
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();  // vertex b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();  // edge ab
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();  // vertex c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();  // edge ac
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {  // edge bc
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = va + vb + vc;  // inside the face
  if (!(std::abs(denom) > 0)) return std::min({ap.norm(), bp.norm(), cp.norm()});
  return (p - (a + ab * (vb / denom) + ac * (vc / denom))).norm();
}

ObstacleField::ObstacleField(btDiscreteDynamicsWorld& world) : world_(world) {}

ObstacleField::~ObstacleField() {
  for (auto& e : entries_) {
    if (e->owned) world_.removeRigidBody(e->body.get());
  }
}

std::size_t ObstacleField::add(const ObstacleShape& shape, const Pose& pose, bool avoided) {
  auto e = std::make_unique<Entry>();
  e->shape = shape;
  e->pose = pose;
  e->pose.orientation.normalize();
  e->avoided = avoided;
  using Kind = ObstacleShape::Kind;
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  switch (shape.kind) {
    case Kind::kBox:
      if (!positive(shape.size.minCoeff()) || !shape.size.allFinite()) {
        throw std::invalid_argument("obstacle box: every edge length must be > 0 m");
      }
      e->collision_shape = std::make_unique<btBoxShape>(toBullet(0.5 * shape.size));
      break;
    case Kind::kSphere:
      if (!positive(shape.radius))
        throw std::invalid_argument("obstacle sphere: radius must be > 0 m");
      e->collision_shape = std::make_unique<btSphereShape>(btScalar(shape.radius));
      break;
    case Kind::kCylinder:
      if (!positive(shape.radius) || !positive(shape.height)) {
        throw std::invalid_argument("obstacle cylinder: radius and height must be > 0 m");
      }
      e->collision_shape = std::make_unique<btCylinderShape>(
          btVector3(btScalar(shape.radius), btScalar(0.5 * shape.height), btScalar(shape.radius)));
      break;
    case Kind::kCapsule:
      if (!positive(shape.radius) || !(shape.height >= 2 * shape.radius)) {
        throw std::invalid_argument(
            "obstacle capsule: radius must be > 0 m and height >= 2 radius");
      }
      e->collision_shape = std::make_unique<btCapsuleShape>(
          btScalar(shape.radius), btScalar(shape.height - 2 * shape.radius));
      break;
    case Kind::kMesh: {
      if (!shape.mesh || shape.mesh->indices.empty()) {
        throw std::invalid_argument("obstacle mesh: no triangles");
      }
      const TriangleMesh& m = *shape.mesh;
      // Bullet reads the shared mesh in place (float vertices, int indices); it outlives us.
      btIndexedMesh part;
      part.m_numTriangles = int(m.triangleCount());
      part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(m.indices.data());
      part.m_triangleIndexStride = 3 * sizeof(int);
      part.m_numVertices = int(m.vertexCount());
      part.m_vertexBase = reinterpret_cast<const unsigned char*>(m.vertices.data());
      part.m_vertexStride = 3 * sizeof(float);
      part.m_vertexType = PHY_FLOAT;
      part.m_indexType = PHY_INTEGER;
      e->triangles = std::make_unique<btTriangleIndexVertexArray>();
      e->triangles->addIndexedMesh(part, PHY_INTEGER);
      e->collision_shape = std::make_unique<btBvhTriangleMeshShape>(e->triangles.get(), true);
      break;
    }
    case Kind::kConvexMesh: {
      if (!shape.mesh || shape.mesh->indices.empty()) {
        throw std::invalid_argument("obstacle convex mesh: no triangles");
      }
      auto hull = std::make_unique<btConvexHullShape>();
      for (std::size_t v = 0; v < shape.mesh->vertexCount(); ++v) {
        hull->addPoint(toBullet(shape.mesh->vertex(v)), false);
      }
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      e->collision_shape = std::move(hull);
      break;
    }
  }
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, e->collision_shape.get());
  info.m_startWorldTransform = transformOf(e->pose);
  e->body = std::make_unique<btRigidBody>(info);
  e->body->setUserPointer(this);  // a contact with this pointer is a contact with an obstacle
  e->body->setUserIndex(int(entries_.size()));
  e->object = e->body.get();
  world_.addRigidBody(e->body.get(), btBroadphaseProxy::StaticFilter,
                      btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  btVector3 lo, hi;
  e->collision_shape->getAabb(e->body->getWorldTransform(), lo, hi);
  e->min = toEigen(lo);
  e->max = toEigen(hi);
  entries_.push_back(std::move(e));
  return entries_.size() - 1;
}

std::size_t ObstacleField::addExternal(btCollisionObject& object) {
  auto e = std::make_unique<Entry>();
  e->owned = false;
  e->object = &object;
  btVector3 lo, hi;
  object.getCollisionShape()->getAabb(object.getWorldTransform(), lo, hi);
  e->min = toEigen(lo);
  e->max = toEigen(hi);
  entries_.push_back(std::move(e));
  return entries_.size() - 1;
}

const btCollisionObject& ObstacleField::object(std::size_t i) const {
  return *entries_[i]->object;
}

bool ObstacleField::contains(const btCollisionObject* object, std::size_t* index) const {
  if (!object) return false;
  if (object->getUserPointer() == this) {
    const int i = object->getUserIndex();
    if (i >= 0 && std::size_t(i) < entries_.size() && entries_[std::size_t(i)]->object == object) {
      if (index) *index = std::size_t(i);
      return true;
    }
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {  // external objects keep their own tags
    if (!entries_[i]->owned && entries_[i]->object == object) {
      if (index) *index = i;
      return true;
    }
  }
  return false;
}

bool ObstacleField::anyWithin(const Vec3& point, double reach) const {
  for (const auto& e : entries_) {
    if (e->avoided && pointBoxDistance(point, e->min, e->max) <= reach) return true;
  }
  return false;
}

std::optional<ObstacleHit> ObstacleField::castRay(const Vec3& from, const Vec3& to) const {
  std::optional<ObstacleHit> best;
  const double length = (to - from).norm();
  if (!(length > 0)) return best;
  const btTransform from_t(btQuaternion::getIdentity(), toBullet(from));
  const btTransform to_t(btQuaternion::getIdentity(), toBullet(to));
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = *entries_[i];
    if (!e.avoided || !segmentMeetsBox(from, to, e.min, e.max)) continue;
    btCollisionWorld::ClosestRayResultCallback hit(toBullet(from), toBullet(to));
    btCollisionWorld::rayTestSingle(from_t, to_t, e.object, e.object->getCollisionShape(),
                                    e.object->getWorldTransform(), hit);
    if (!hit.hasHit()) continue;
    const double distance = double(hit.m_closestHitFraction) * length;
    if (best && distance >= best->distance) continue;
    Vec3 normal = toEigen(hit.m_hitNormalWorld);
    if (normal.squaredNorm() > 0) normal.normalize();
    if (normal.dot(to - from) > 0) normal = -normal;  // a mesh's back face: face the ray
    best = ObstacleHit{distance, from + (to - from) * double(hit.m_closestHitFraction), normal, i};
  }
  return best;
}

double ObstacleField::entryDistance(const Entry& e, const Vec3& point, double limit) const {
  using Kind = ObstacleShape::Kind;
  const Vec3 p = e.pose.orientation.conjugate() * (point - e.pose.position);  // obstacle frame
  const ObstacleShape& s = e.shape;
  switch (s.kind) {
    case Kind::kBox:
      return pointBoxDistance(p, -0.5 * s.size, 0.5 * s.size);
    case Kind::kSphere:
      return std::max(0.0, p.norm() - s.radius);
    case Kind::kCylinder: {
      const double radial = std::max(0.0, std::hypot(p.x(), p.z()) - s.radius);
      const double axial = std::max(0.0, std::abs(p.y()) - 0.5 * s.height);
      return std::hypot(radial, axial);
    }
    case Kind::kCapsule: {
      const double half = 0.5 * s.height - s.radius;
      const Vec3 on_axis(0.0, std::clamp(p.y(), -half, half), 0.0);
      return std::max(0.0, (p - on_axis).norm() - s.radius);
    }
    case Kind::kMesh: {
      NearestTriangle nearest;
      nearest.point = p;
      nearest.best = limit;
      const btVector3 lo = toBullet(p - Vec3::Constant(limit)),
                      hi = toBullet(p + Vec3::Constant(limit));
      static_cast<const btBvhTriangleMeshShape*>(e.collision_shape.get())
          ->processAllTriangles(&nearest, lo, hi);
      return nearest.best;
    }
    case Kind::kConvexMesh: {
      const TriangleMesh& m = *s.mesh;
      double best = limit;
      for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        best = std::min(best, pointTriangleDistance(p, m.vertex(std::size_t(m.indices[3 * t])),
                                                    m.vertex(std::size_t(m.indices[3 * t + 1])),
                                                    m.vertex(std::size_t(m.indices[3 * t + 2]))));
      }
      return best;
    }
  }
  return limit;
}

double ObstacleField::surfaceDistance(const Vec3& point, double limit) const {
  double best = limit;
  for (const auto& e : entries_) {
    if (!e->owned || !e->avoided || pointBoxDistance(point, e->min, e->max) >= best) continue;
    best = std::min(best, entryDistance(*e, point, best));
  }
  return best;
}

}  // namespace flock2
