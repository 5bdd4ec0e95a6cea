#pragma once
// Triangle meshes of Bullet collision shapes, so any body of a world can be drawn.

#include <map>
#include <memory>

#include "flock2/world/triangle_mesh.hpp"

class btCollisionShape;

namespace flock2 {

/// The triangles of a Bullet shape in its own frame [m]: boxes, spheres, cylinders (y axis),
/// capsules (y axis), convex hulls, static triangle meshes (scaled too) and compounds of these.
/// Other shapes give an empty mesh (they are not drawn).
TriangleMesh meshOfShape(const btCollisionShape& shape);

/// meshOfShape() once per shape: several bodies sharing a shape share its mesh.
class ShapeMeshCache {
 public:
  /// The mesh of `shape`, built on first use.
  const TriangleMesh& of(const btCollisionShape& shape);

 private:
  std::map<const btCollisionShape*, std::unique_ptr<TriangleMesh>> meshes_;
};

}  // namespace flock2
