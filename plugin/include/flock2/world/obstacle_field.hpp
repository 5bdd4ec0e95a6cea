#pragma once
// Static obstacles in a caller's Bullet world, and the parallel-safe queries birds make of them.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "flock2/flight/body_state.hpp"
#include "flock2/world/triangle_mesh.hpp"

class btDiscreteDynamicsWorld;
class btCollisionObject;
class btCollisionShape;
class btRigidBody;
class btTriangleIndexVertexArray;

namespace flock2 {

/// Where an obstacle stands: its shape's origin [m] and orientation, world frame.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

/// A primitive or mesh obstacle's shape, in its own frame [m]. Primitives are centred on the
/// origin; cylinders and capsules stand along the local y axis.
struct ObstacleShape {
  enum class Kind { kBox, kSphere, kCylinder, kCapsule, kMesh, kConvexMesh };
  Kind kind = Kind::kBox;
  Vec3 size{1.0, 1.0, 1.0};  ///< box edge lengths [m]
  double radius = 0.5;       ///< sphere, cylinder, capsule radius [m]
  double height = 1.0;       ///< cylinder and capsule total height (capsule: caps included) [m]
  /// kMesh (static triangle BVH) and kConvexMesh (convex hull of its vertices): the triangles,
  /// already scaled, in the obstacle frame [m]. Shared, so one file can stand in many places.
  std::shared_ptr<const TriangleMesh> mesh;
};

/// A ray's first hit on an obstacle.
struct ObstacleHit {
  double distance = 0;         ///< from the ray's start [m]
  Vec3 point = Vec3::Zero();   ///< [m]
  Vec3 normal = Vec3::Zero();  ///< unit surface normal at the hit, facing the ray's start
  std::size_t obstacle = 0;    ///< index in the field
};

/// The static obstacles (and the ground) one scene or caller put into a world: owns their shapes
/// and bodies and answers ray and distance queries.
///
/// Threads: castRay() and surfaceDistance() only read the obstacles' shapes and transforms
/// (Bullet's static btCollisionWorld::rayTestSingle per obstacle, never the world's shared
/// rayTest stack; docs/design.md, "Measured facts about Bullet 3.24"), so they may run on many
/// threads at once, while the world is not stepping or from inside its pre-tick callback. add*()
/// is set-up only.
class ObstacleField {
 public:
  /// Obstacles go into `world`, which must outlive the field.
  explicit ObstacleField(btDiscreteDynamicsWorld& world);
  /// Removes every body the field added.
  ~ObstacleField();
  ObstacleField(const ObstacleField&) = delete;
  ObstacleField& operator=(const ObstacleField&) = delete;

  /// Adds a static obstacle (mass 0, Bullet's static group) and returns its index. `avoided`:
  /// whether birds see it in castRay() (false for the ground, which the altitude band handles).
  /// Throws std::invalid_argument for a non-positive size or a missing mesh.
  std::size_t add(const ObstacleShape& shape, const Pose& pose, bool avoided = true);
  /// Makes a caller's own static object visible to castRay() (not owned; it must stay in the
  /// world and not move while the field is used). surfaceDistance() does not see it.
  std::size_t addExternal(btCollisionObject& object);

  std::size_t size() const { return entries_.size(); }
  /// The Bullet object of obstacle `i`.
  const btCollisionObject& object(std::size_t i) const;
  /// Whether obstacle `i` is avoided (castRay sees it) and whether the field owns it.
  bool avoided(std::size_t i) const { return entries_[i]->avoided; }
  /// World-space bounding box of obstacle `i` [m].
  Vec3 boundsMin(std::size_t i) const { return entries_[i]->min; }
  Vec3 boundsMax(std::size_t i) const { return entries_[i]->max; }
  /// Whether `object` is one of this field's obstacles (owned or external); sets `index`.
  bool contains(const btCollisionObject* object, std::size_t* index = nullptr) const;

  /// The first avoided obstacle on the segment from `from` to `to` [m], if any.
  std::optional<ObstacleHit> castRay(const Vec3& from, const Vec3& to) const;
  /// Whether any avoided obstacle's bounding box comes within `reach` [m] of `point`.
  bool anyWithin(const Vec3& point, double reach) const;
  /// Distance [m] from `point` to the nearest surface of an owned, avoided obstacle (not the
  /// ground): 0 inside a primitive, the distance to the nearest triangle for a mesh, or `limit`
  /// when nothing is within `limit`.
  double surfaceDistance(const Vec3& point, double limit) const;

 private:
  struct Entry {
    ObstacleShape shape;
    Pose pose;
    bool avoided = true;
    bool owned = true;
    Vec3 min, max;                        // world AABB
    btCollisionObject* object = nullptr;  // owned: body.get(); external: the caller's
    std::unique_ptr<btTriangleIndexVertexArray> triangles;
    std::unique_ptr<btCollisionShape> collision_shape;
    std::unique_ptr<btRigidBody> body;
  };
  double entryDistance(const Entry& e, const Vec3& point, double limit) const;

  btDiscreteDynamicsWorld& world_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

/// Distance [m] from `p` to the triangle (a, b, c) (closest point by Voronoi regions).
double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace flock2
