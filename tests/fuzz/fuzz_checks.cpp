#include "fuzz/fuzz_checks.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "flock2/scene/scene_loader.hpp"
#include "flock2/world/obstacle_field.hpp"
#include "flock2/world/triangle_mesh.hpp"

namespace flock2::fuzz {
namespace {

struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property failed: %s\n", what);
  std::abort();
}

}  // namespace

void checkSceneInput(const std::uint8_t* data, std::size_t size) {
  std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (const auto split = input.find("\n--\n"); split != std::string::npos) {
    std::size_t start = split + 4;
    while (start < input.size()) {
      std::size_t end = input.find('\n', start);
      if (end == std::string::npos) end = input.size();
      overrides.push_back(input.substr(start, end - start));
      start = end + 1;
    }
    input.resize(split);
  }
  try {
    const Scene scene = parseScene(input, "fuzz", overrides);
    const std::string resolved = resolvedSceneToml(scene);
    const Scene again = parseScene(resolved, "fuzz");
    // The header comments name the --set overrides, which the reloaded scene no longer has.
    auto body = [](const std::string& text) { return text.substr(text.find("\n[simulation]")); };
    if (body(resolvedSceneToml(again)) != body(resolved)) {
      std::fprintf(stderr, "round trip changed the scene:\n%s\n", resolved.c_str());
      std::abort();
    }
  } catch (const SceneError&) {
    // A bad scene is an error message: the expected outcome for most inputs.
  }
}

void checkMeshInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return;
  static const char* const kFormats[] = {"obj", "stl", "ply", "gltf", "glb", "fbx"};
  TriangleMesh mesh;
  try {
    mesh = parseTriangleMesh(data + 1, size - 1, kFormats[data[0] % 6], "fuzz");
  } catch (const MeshError&) {
    return;  // a bad file is an error message
  }
  require(!mesh.indices.empty() && mesh.indices.size() % 3 == 0, "whole triangles");
  for (float v : mesh.vertices) require(std::isfinite(v), "finite vertices");
  for (int i : mesh.indices)
    require(i >= 0 && std::size_t(i) < mesh.vertexCount(), "indices in range");
  // As an obstacle: Bullet builds its BVH, and rays and distances are answered.
  static World w;
  ObstacleField field(w.world);
  ObstacleShape shape;
  shape.kind = ObstacleShape::Kind::kMesh;
  shape.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
  field.add(shape, {});
  const Vec3 lo = shape.mesh->min, hi = shape.mesh->max;
  const Vec3 centre = 0.5 * (lo + hi);
  const double reach = (hi - lo).norm() + 1.0;
  if (std::isfinite(reach) && reach < 1e15) {
    (void)field.castRay(centre - Vec3(reach, 0.1, 0.2), centre + Vec3(reach, 0.1, 0.2));
    (void)field.surfaceDistance(centre + Vec3(0.3, reach, 0.1), 2 * reach);
  }
}

}  // namespace flock2::fuzz
