#include "flock2/world/triangle_mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>

namespace flock2 {
namespace {

// Triangulate, merge duplicates, bake node transforms into the vertices, and sort primitives
// by type so points and lines can be skipped. Validation catches malformed index data.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType |
                                  aiProcess_ValidateDataStructure;

TriangleMesh collect(const aiScene* scene, const std::string& name) {
  TriangleMesh mesh;
  std::size_t triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!in || !(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    triangles += in->mNumFaces;
  }
  if (triangles > kMaxMeshTriangles) {
    throw MeshError(name + ": " + std::to_string(triangles) + " triangles; at most " +
                    std::to_string(kMaxMeshTriangles) + " fit one mesh (split it)");
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!in || !(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !in->mVertices) continue;
    const std::size_t base = mesh.vertexCount();
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw MeshError(name + ": vertex " + std::to_string(base + v) + " is not finite");
      }
      mesh.vertices.insert(mesh.vertices.end(), {p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a mixed mesh
      const unsigned a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
      if (a >= in->mNumVertices || b >= in->mNumVertices || c >= in->mNumVertices) {
        throw MeshError(name + ": a face refers to a vertex that does not exist");
      }
      const Vec3 pa = mesh.vertex(base + a), pb = mesh.vertex(base + b), pc = mesh.vertex(base + c);
      const double area2 = (pb - pa).cross(pc - pa).norm();
      const double scale = std::max({(pb - pa).squaredNorm(), (pc - pa).squaredNorm(), 1e-300});
      if (a == b || b == c || a == c || !(area2 > 1e-12 * scale)) {
        ++mesh.dropped_degenerate;
        continue;
      }
      mesh.indices.insert(mesh.indices.end(), {int(base + a), int(base + b), int(base + c)});
    }
  }
  if (mesh.indices.empty()) {
    throw MeshError(name +
                    (mesh.dropped_degenerate
                         ? ": every triangle is degenerate (zero area)"
                         : ": contains no triangles (an empty file, or only points and lines)"));
  }
  // Bounding box over the vertices the triangles use.
  mesh.min = Vec3::Constant(std::numeric_limits<double>::infinity());
  mesh.max = -mesh.min;
  for (int i : mesh.indices) {
    mesh.min = mesh.min.cwiseMin(mesh.vertex(std::size_t(i)));
    mesh.max = mesh.max.cwiseMax(mesh.vertex(std::size_t(i)));
  }
  return mesh;
}

// The formats this project reads (issue 6): OBJ, glTF/GLB, STL, PLY, FBX. Others are refused,
// which keeps the rest of assimp's importers out of reach of untrusted files.
bool supportedFormat(std::string ext) {
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == "obj" || ext == "gltf" || ext == "glb" || ext == "stl" || ext == "ply" ||
         ext == "fbx";
}

std::string unsupported(const std::string& name, const std::string& ext) {
  return name + ": unsupported mesh format '." + ext + "' (use OBJ, glTF/GLB, STL, PLY or FBX)";
}

// assimp 5.2.5 loops for ever on an ASCII or binary PLY header with a line it does not know
// (found by tools/fuzz.sh mesh; tests/fuzz/regressions/mesh/ply-unknown-header-line). So the
// header is checked here first: every line up to end_header must start with a PLY keyword.
void checkPlyHeader(const char* data, std::size_t size, const std::string& name) {
  std::size_t pos = 0;
  for (int line = 1; pos < size; ++line) {
    std::size_t end = pos;
    while (end < size && data[end] != '\n') ++end;
    std::string text(data + pos, end - pos);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const std::string word = text.substr(0, text.find_first_of(" \t"));
    if (line == 1 && word != "ply") throw MeshError(name + ": not a PLY file (no 'ply' line 1)");
    if (word == "end_header") return;
    if (line > 1 && word != "format" && word != "comment" && word != "obj_info" &&
        word != "element" && word != "property") {
      throw MeshError(name + ": malformed PLY header at line " + std::to_string(line) + " ('" +
                      text.substr(0, 40) + "')");
    }
    pos = end + 1;
  }
  throw MeshError(name + ": malformed PLY header (no end_header line)");
}

}  // namespace

TriangleMesh parseTriangleMesh(const void* data, std::size_t size, const std::string& format_hint,
                               const std::string& name) {
  if (!supportedFormat(format_hint)) throw MeshError(unsupported(name, format_hint));
  if (size == 0) throw MeshError(name + ": the file is empty");
  if (format_hint == "ply" || format_hint == "PLY") {
    checkPlyHeader(static_cast<const char*>(data), size, name);
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(data, size, kImportFlags, format_hint.c_str());
  if (!scene) throw MeshError(name + ": " + importer.GetErrorString());
  return collect(scene, name);
}

TriangleMesh loadTriangleMesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw MeshError(name + ": no such file");
  if (std::filesystem::is_directory(status))
    throw MeshError(name + ": is a folder, not a mesh file");
  if (!std::filesystem::is_regular_file(status)) throw MeshError(name + ": is not a regular file");
  std::string ext = path.extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  if (!supportedFormat(ext)) throw MeshError(unsupported(name, ext));
  if (!std::ifstream(path, std::ios::binary))
    throw MeshError(name + ": cannot be read (permissions?)");
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throw MeshError(name + ": the file is empty");
  if (ext == "ply" || ext == "PLY") {  // the header, up to 1 MB of it (see checkPlyHeader)
    std::ifstream in(path, std::ios::binary);
    std::string head(1 << 20, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    checkPlyHeader(head.data(), std::size_t(in.gcount()), name);
  }
  // From the file itself, so a glTF's buffers and an OBJ's materials resolve beside it.
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), kImportFlags);
  if (!scene) throw MeshError(name + ": " + importer.GetErrorString());
  return collect(scene, name);
}

}  // namespace flock2
