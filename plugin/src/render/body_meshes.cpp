#include "flock2/render/body_meshes.hpp"

#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <btBulletCollisionCommon.h>

#include <cmath>
#include <numbers>

namespace flock2 {
namespace {

void addVertex(TriangleMesh& m, const Vec3& p) {
  m.vertices.insert(m.vertices.end(), {float(p.x()), float(p.y()), float(p.z())});
}

// A ring-and-cap surface of revolution about y: `profile` gives (radius, y) from bottom to top.
void addRevolution(TriangleMesh& m, const std::vector<std::pair<double, double>>& profile,
                   int sides) {
  const int base = int(m.vertexCount());
  for (const auto& [r, y] : profile) {
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * kPi * k / sides;
      addVertex(m, Vec3(r * std::cos(a), y, r * std::sin(a)));
    }
  }
  for (int ring = 0; ring + 1 < int(profile.size()); ++ring) {
    for (int k = 0; k < sides; ++k) {
      const int a = base + ring * sides + k, b = base + ring * sides + (k + 1) % sides;
      const int c = a + sides, d = b + sides;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  }
  // Caps: fans from the bottom and top ring centres.
  const int bottom = int(m.vertexCount()), top = bottom + 1;
  addVertex(m, Vec3(0, profile.front().second, 0));
  addVertex(m, Vec3(0, profile.back().second, 0));
  const int last = base + (int(profile.size()) - 1) * sides;
  for (int k = 0; k < sides; ++k) {
    m.indices.insert(m.indices.end(), {bottom, base + k, base + (k + 1) % sides});
    m.indices.insert(m.indices.end(), {top, last + (k + 1) % sides, last + k});
  }
}

void addShape(TriangleMesh& m, const btCollisionShape& shape, const btTransform& at) {
  const int first_vertex = int(m.vertexCount());
  switch (shape.getShapeType()) {
    case BOX_SHAPE_PROXYTYPE: {
      const btVector3 h = static_cast<const btBoxShape&>(shape).getHalfExtentsWithMargin();
      for (int v = 0; v < 8; ++v) {
        addVertex(
            m, Vec3((v & 1 ? 1 : -1) * h.x(), (v & 2 ? 1 : -1) * h.y(), (v & 4 ? 1 : -1) * h.z()));
      }
      const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
      for (const auto& f : faces) {
        m.indices.insert(m.indices.end(),
                         {first_vertex + f[0], first_vertex + f[1], first_vertex + f[2]});
      }
      break;
    }
    case SPHERE_SHAPE_PROXYTYPE: {
      const double r = static_cast<const btSphereShape&>(shape).getRadius();
      std::vector<std::pair<double, double>> profile;
      for (int k = 1; k < 12; ++k) {
        const double a = kPi * k / 12 - kPi / 2;
        profile.emplace_back(r * std::cos(a), r * std::sin(a));
      }
      addRevolution(m, profile, 24);
      break;
    }
    case CYLINDER_SHAPE_PROXYTYPE: {
      const btVector3 h = static_cast<const btCylinderShape&>(shape).getHalfExtentsWithMargin();
      addRevolution(m, {{h.x(), -h.y()}, {h.x(), h.y()}}, 24);
      break;
    }
    case CAPSULE_SHAPE_PROXYTYPE: {
      const auto& c = static_cast<const btCapsuleShape&>(shape);
      const double r = c.getRadius(), half = c.getHalfHeight();
      std::vector<std::pair<double, double>> profile;
      for (int k = 1; k <= 6; ++k) {  // lower cap, then upper cap
        const double a = kPi / 2 * k / 6;
        profile.emplace_back(r * std::sin(a), -half - r * std::cos(a));
      }
      for (int k = 6; k >= 1; --k) {
        const double a = kPi / 2 * k / 6;
        profile.emplace_back(r * std::sin(a), half + r * std::cos(a));
      }
      addRevolution(m, profile, 24);
      break;
    }
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto& compound = static_cast<const btCompoundShape&>(shape);
      for (int i = 0; i < compound.getNumChildShapes(); ++i) {
        addShape(m, *compound.getChildShape(i), at * compound.getChildTransform(i));
      }
      return;  // children placed themselves
    }
    case TRIANGLE_MESH_SHAPE_PROXYTYPE:
    case SCALED_TRIANGLE_MESH_SHAPE_PROXYTYPE: {
      struct Collect : btTriangleCallback {
        TriangleMesh* mesh;
        void processTriangle(btVector3* t, int, int) override {
          const int base = int(mesh->vertexCount());
          for (int k = 0; k < 3; ++k) addVertex(*mesh, Vec3(t[k].x(), t[k].y(), t[k].z()));
          mesh->indices.insert(mesh->indices.end(), {base, base + 1, base + 2});
        }
      } collect;
      collect.mesh = &m;
      const btVector3 big(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
      static_cast<const btConcaveShape&>(shape).processAllTriangles(&collect, -big, big);
      break;
    }
    default:
      if (shape.isConvex()) {  // convex hulls and the rest: their hull's triangles
        btShapeHull hull(static_cast<const btConvexShape*>(&shape));
        hull.buildHull(0);
        for (int v = 0; v < hull.numVertices(); ++v) {
          const btVector3& p = hull.getVertexPointer()[v];
          addVertex(m, Vec3(p.x(), p.y(), p.z()));
        }
        for (int i = 0; i + 2 < hull.numIndices(); i += 3) {
          const unsigned* idx = hull.getIndexPointer() + i;
          m.indices.insert(m.indices.end(), {first_vertex + int(idx[0]), first_vertex + int(idx[1]),
                                             first_vertex + int(idx[2])});
        }
      }
      break;
  }
  // Place the vertices this shape added.
  for (int v = first_vertex; v < int(m.vertexCount()); ++v) {
    const btVector3 p =
        at * btVector3(m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]);
    m.vertices[3 * v] = float(p.x()), m.vertices[3 * v + 1] = float(p.y()),
                   m.vertices[3 * v + 2] = float(p.z());
  }
}

}  // namespace

TriangleMesh meshOfShape(const btCollisionShape& shape) {
  TriangleMesh m;
  btTransform identity;
  identity.setIdentity();
  addShape(m, shape, identity);
  return m;
}

const TriangleMesh& ShapeMeshCache::of(const btCollisionShape& shape) {
  auto& slot = meshes_[&shape];
  if (!slot) slot = std::make_unique<TriangleMesh>(meshOfShape(shape));
  return *slot;
}

}  // namespace flock2
