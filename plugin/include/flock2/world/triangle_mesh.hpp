#pragma once
// Triangle meshes read from files with assimp (OBJ, glTF, STL, PLY, FBX, ...), for static
// obstacles and for drawing.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "flock2/flight/body_state.hpp"

namespace flock2 {

/// A mesh file that cannot be used. The message starts with the file name and says what is
/// wrong ("meshes/x.obj: no such file").
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One triangle mesh in its file's coordinates [m]: every mesh of the file with its node
/// transforms applied, joined, triangulated, and without degenerate triangles.
struct TriangleMesh {
  std::vector<float> vertices;         ///< x, y, z per vertex [m] (float: Bullet's precision)
  std::vector<int> indices;            ///< three vertex indices per triangle
  std::size_t dropped_degenerate = 0;  ///< zero-area triangles the loader dropped
  Vec3 min = Vec3::Zero();             ///< bounding box [m]
  Vec3 max = Vec3::Zero();

  std::size_t triangleCount() const { return indices.size() / 3; }
  std::size_t vertexCount() const { return vertices.size() / 3; }
  Vec3 vertex(std::size_t i) const {
    return Vec3(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
  }
};

/// Most triangles one mesh may have: Bullet's quantized BVH packs triangle ids into 21 bits
/// (docs/design.md, "Measured facts about Bullet 3.24").
inline constexpr std::size_t kMaxMeshTriangles = std::size_t(1) << 21;

/// Reads `path` (OBJ, glTF/GLB, STL, PLY or FBX) with assimp. Throws MeshError naming the file
/// when it is missing, a folder, not a regular file, unreadable, empty, in another format,
/// malformed, has no triangles, has a non-finite vertex, or has more than kMaxMeshTriangles
/// triangles. Degenerate triangles (zero area or a repeated vertex) are dropped and counted.
/// assimp runs in a forked child process: a file that crashes it (Debian's assimp 5.2.5 aborts
/// on some) or keeps it busy past `timeout_seconds` is a MeshError too, never a crash or hang.
TriangleMesh loadTriangleMesh(const std::filesystem::path& path, double timeout_seconds = 60.0);

/// Reads a mesh from memory; `format_hint` is a file extension such as "obj" and `name` is used
/// in messages. Same checks and isolation as loadTriangleMesh.
TriangleMesh parseTriangleMesh(const void* data, std::size_t size, const std::string& format_hint,
                               const std::string& name, double timeout_seconds = 60.0);

}  // namespace flock2
