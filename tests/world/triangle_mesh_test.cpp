// Mesh files: every bad file is a MeshError naming it; degenerate triangles never crash.
#include "flock2/world/triangle_mesh.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace flock2 {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "flock2-mesh-test";
  fs::create_directories(dir);
  return dir / name;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The message of the MeshError loading `path` throws ("" if it loads).
std::string errorOf(const fs::path& path) {
  try {
    loadTriangleMesh(path);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

TEST(TriangleMesh, ProjectMeshesLoadWithTheirDocumentedSize) {
  const TriangleMesh tower = loadTriangleMesh(fs::path(FLOCK2_SOURCE_DIR) / "meshes/tower.obj");
  EXPECT_EQ(tower.dropped_degenerate, 0u);
  EXPECT_NEAR(tower.min.y(), 0.0, 1e-6);
  EXPECT_NEAR(tower.max.y(), 40.0, 1e-6);
  EXPECT_NEAR(tower.max.x() - tower.min.x(), 6.0, 1e-6);
  const TriangleMesh bird = loadTriangleMesh(fs::path(FLOCK2_SOURCE_DIR) / "meshes/starling.obj");
  EXPECT_NEAR(bird.max.z() - bird.min.z(), 0.38, 0.01);  // span
  EXPECT_NEAR(bird.max.x() - bird.min.x(), 0.20, 0.01);  // length
  EXPECT_GT(bird.max.x(), -bird.min.x() - 0.05);         // faces +x: the beak is forward
}

TEST(TriangleMesh, MissingFolderFifoEmptyAndUnsupportedFilesAreNamedErrors) {
  const fs::path missing = scratch("missing.obj");
  fs::remove(missing);
  EXPECT_EQ(errorOf(missing), missing.string() + ": no such file");
  const fs::path folder = scratch("folder.obj");
  fs::create_directories(folder);
  EXPECT_EQ(errorOf(folder), folder.string() + ": is a folder, not a mesh file");
  // A FIFO cannot be read as a file (reading it would block for ever).
  const fs::path fifo = scratch("fifo.obj");
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo), fifo.string() + ": is not a regular file");
  const fs::path empty = write("empty.obj", "");
  EXPECT_EQ(errorOf(empty), empty.string() + ": the file is empty");
  const fs::path unsupported = write("mesh.xyz", "v 0 0 0\n");
  EXPECT_EQ(errorOf(unsupported), unsupported.string() +
                                      ": unsupported mesh format '.xyz' (use "
                                      "OBJ, glTF/GLB, STL, PLY or FBX)");
}

TEST(TriangleMesh, MalformedAndTriangleFreeFilesAreNamedErrors) {
  const fs::path garbage = write("garbage.stl", "solid x\n facet normal zzz\n endsolid\n");
  const std::string g = errorOf(garbage);
  EXPECT_EQ(g.rfind(garbage.string() + ": ", 0), 0u) << g;
  const fs::path points = write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n");
  const std::string p = errorOf(points);
  EXPECT_EQ(p.rfind(points.string() + ": ", 0), 0u) << p;
  EXPECT_NE(p.find("no triangles"), std::string::npos) << p;
}

TEST(TriangleMesh, DegenerateTrianglesAreDroppedAndCounted) {
  // One good triangle, one with a repeated vertex, one with three collinear vertices.
  const fs::path mixed = write("mixed.obj",
                               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
                               "f 1 2 3\nf 1 1 2\nf 1 2 4\n");
  const TriangleMesh m = loadTriangleMesh(mixed);
  EXPECT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(m.dropped_degenerate, 2u);
  const fs::path flat = write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_EQ(errorOf(flat), flat.string() + ": every triangle is degenerate (zero area)");
}

// Found by tools/fuzz.sh mesh: assimp 5.2.5 hangs on a PLY header line it does not know.
TEST(TriangleMesh, APlyHeaderWithAnUnknownLineIsAnErrorNotAHang) {
  const fs::path bad = write("unknown-line.ply",
                             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\neeednah_dr\n"
                             "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(errorOf(bad), bad.string() + ": malformed PLY header at line 9 ('eeednah_dr')");
  const fs::path good =
      write("good.ply",
            "ply\nformat ascii 1.0\ncomment ok\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nelement face 1\n"
            "property list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(loadTriangleMesh(good).triangleCount(), 1u);
}

// Found by tools/fuzz.sh mesh: this PLY makes assimp 5.2.5 abort in an ai_assert of its
// triangulation. The import runs in a child process, so it is an error here, not a crash.
TEST(TriangleMesh, AFileThatCrashesAssimpIsAnError) {
  std::ifstream in(
      fs::path(FLOCK2_SOURCE_DIR) / "tests/fuzz/regressions/mesh/ply-triangulate-assert",
      std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(bytes.empty());
  const fs::path bad = write("assert.ply", bytes.substr(1));  // the fuzz input's format byte off
  EXPECT_EQ(errorOf(bad), bad.string() +
                              ": assimp crashed reading the file (signal 6); the "
                              "file is malformed");
}

TEST(TriangleMesh, NonFiniteVerticesAreRejected) {
  const fs::path bad = write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string e = errorOf(bad);
  EXPECT_EQ(e.rfind(bad.string() + ": ", 0), 0u) << e;
}

}  // namespace
}  // namespace flock2
