#include "flock2/world/triangle_mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>

namespace flock2 {
namespace {

// Triangulate, merge duplicates, bake node transforms into the vertices, and sort primitives
// by type so points and lines can be skipped. Validation catches malformed index data.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType |
                                  aiProcess_ValidateDataStructure;

// The triangles of every triangle mesh of a scene, joined, as assimp gives them: checked for
// nothing yet (the parent process checks, see validate()).
struct RawMesh {
  std::vector<float> vertices;         // x, y, z per vertex
  std::vector<std::uint32_t> indices;  // three per triangle; kBadIndex: out of range
  std::uint64_t triangles = 0;         // triangle faces in the file
};
constexpr std::uint32_t kBadIndex = 0xffffffffu;

RawMesh extract(const aiScene* scene) {
  RawMesh raw;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!in || !(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !in->mVertices) continue;
    raw.triangles += in->mNumFaces;
    if (raw.triangles > kMaxMeshTriangles) return raw;  // the parent reports it
    const std::size_t base = raw.vertices.size() / 3;
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      raw.vertices.insert(raw.vertices.end(),
                          {in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z});
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a mixed mesh
      for (unsigned k = 0; k < 3; ++k) {
        const unsigned i = face.mIndices[k];
        raw.indices.push_back(i < in->mNumVertices ? std::uint32_t(base + i) : kBadIndex);
      }
    }
  }
  return raw;
}

TriangleMesh validate(RawMesh raw, const std::string& name) {
  if (raw.triangles > kMaxMeshTriangles) {
    throw MeshError(name + ": more than " + std::to_string(kMaxMeshTriangles) +
                    " triangles; that many do not fit one mesh (split it)");
  }
  TriangleMesh mesh;
  mesh.vertices = std::move(raw.vertices);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!std::isfinite(mesh.vertices[v])) {
      throw MeshError(name + ": vertex " + std::to_string(v / 3) + " is not finite");
    }
  }
  for (std::size_t t = 0; t + 2 < raw.indices.size(); t += 3) {
    const std::uint32_t a = raw.indices[t], b = raw.indices[t + 1], c = raw.indices[t + 2];
    if (a == kBadIndex || b == kBadIndex || c == kBadIndex) {
      throw MeshError(name + ": a face refers to a vertex that does not exist");
    }
    const Vec3 pa = mesh.vertex(a), pb = mesh.vertex(b), pc = mesh.vertex(c);
    const double area2 = (pb - pa).cross(pc - pa).norm();
    const double scale = std::max({(pb - pa).squaredNorm(), (pc - pa).squaredNorm(), 1e-300});
    if (a == b || b == c || a == c || !(area2 > 1e-12 * scale)) {
      ++mesh.dropped_degenerate;
      continue;
    }
    mesh.indices.insert(mesh.indices.end(), {int(a), int(b), int(c)});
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

// --- Isolation: assimp runs in a child process -------------------------------------------------
// Debian's assimp 5.2.5 aborts on some malformed files (an ai_assert in its triangulation, found
// by tools/fuzz.sh mesh) and loops for ever on others. So every import runs in a forked child
// that sends the raw triangles back through a pipe; a crash, a hang past the time limit or an
// import error in the child is a MeshError in the parent, which never runs assimp itself.

bool writeAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n, size -= std::size_t(n);
  }
  return true;
}

template <typename T>
bool writeVector(int fd, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  return writeAll(fd, &n, sizeof n) && writeAll(fd, v.data(), n * sizeof(T));
}

// Reads a whole message from `fd` until EOF or `deadline`; false on timeout.
bool readUntilEof(int fd, std::string& out, std::chrono::steady_clock::time_point deadline) {
  char buf[65536];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, int(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    out.append(buf, std::size_t(n));
  }
}

template <typename T>
bool readVector(const std::string& in, std::size_t& pos, std::vector<T>& v) {
  std::uint64_t n = 0;
  if (in.size() - pos < sizeof n) return false;
  std::memcpy(&n, in.data() + pos, sizeof n);
  pos += sizeof n;
  if (n > (in.size() - pos) / sizeof(T)) return false;
  v.resize(n);
  if (n > 0) std::memcpy(v.data(), in.data() + pos, n * sizeof(T));  // data() may be null at 0
  pos += n * sizeof(T);
  return true;
}

RawMesh importIsolated(const std::function<const aiScene*(Assimp::Importer&)>& read,
                       const std::string& name, double timeout_seconds) {
  int fds[2];
  if (::pipe(fds) != 0) throw MeshError(name + ": cannot start the mesh reader (pipe failed)");
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]), ::close(fds[1]);
    throw MeshError(name + ": cannot start the mesh reader (fork failed)");
  }
  if (child == 0) {  // the child: import, send, leave without running the parent's exit code
    ::close(fds[0]);
    // Die of a crash quietly: the default action, not handlers inherited from the parent (a
    // sanitizer's or a fuzzer's would report the child's crash as the parent's). assimp's own
    // messages go nowhere; its error string comes back through the pipe.
    for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, STDERR_FILENO);
    Assimp::Importer importer;
    const aiScene* scene = nullptr;
    try {
      scene = read(importer);
    } catch (...) {
    }
    if (!scene) {
      const std::string error = importer.GetErrorString();
      const char status = 1;
      writeAll(fds[1], &status, 1);
      writeAll(fds[1], error.data(), error.size());
    } else {
      const RawMesh raw = extract(scene);
      const char status = 0;
      (void)(writeAll(fds[1], &status, 1) &&
             writeAll(fds[1], &raw.triangles, sizeof raw.triangles) &&
             writeVector(fds[1], raw.vertices) && writeVector(fds[1], raw.indices));
    }
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string message;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(timeout_seconds * 1000));
  const bool finished = readUntilEof(fds[0], message, deadline);
  ::close(fds[0]);
  if (!finished) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished) {
    throw MeshError(name + ": assimp did not finish reading the file within " +
                    std::to_string(int(timeout_seconds)) + " s (a malformed or huge file?)");
  }
  if (WIFSIGNALED(status)) {
    throw MeshError(name + ": assimp crashed reading the file (signal " +
                    std::to_string(WTERMSIG(status)) + "); the file is malformed");
  }
  if (message.empty()) throw MeshError(name + ": the mesh reader stopped without an answer");
  if (message[0] == 1) {
    const std::string error = message.substr(1);
    throw MeshError(name + ": " +
                    (error.empty() ? std::string("assimp could not read it") : error));
  }
  RawMesh raw;
  std::size_t pos = 1;
  if (message.size() < pos + sizeof raw.triangles) throw MeshError(name + ": truncated mesh data");
  std::memcpy(&raw.triangles, message.data() + pos, sizeof raw.triangles);
  pos += sizeof raw.triangles;
  if (!readVector(message, pos, raw.vertices) || !readVector(message, pos, raw.indices)) {
    throw MeshError(name + ": truncated mesh data from the reader");
  }
  return raw;
}

// The formats this project reads: OBJ, glTF/GLB, STL, PLY, FBX. Others are refused,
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
                               const std::string& name, double timeout_seconds) {
  if (!supportedFormat(format_hint)) throw MeshError(unsupported(name, format_hint));
  if (size == 0) throw MeshError(name + ": the file is empty");
  if (format_hint == "ply" || format_hint == "PLY") {
    checkPlyHeader(static_cast<const char*>(data), size, name);
  }
  const std::string hint = format_hint;
  return validate(importIsolated(
                      [&](Assimp::Importer& importer) {
                        return importer.ReadFileFromMemory(data, size, kImportFlags, hint.c_str());
                      },
                      name, timeout_seconds),
                  name);
}

TriangleMesh loadTriangleMesh(const std::filesystem::path& path, double timeout_seconds) {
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
  const std::string file = path.string();
  return validate(
      importIsolated(
          [&](Assimp::Importer& importer) { return importer.ReadFile(file, kImportFlags); }, name,
          timeout_seconds),
      name);
}

}  // namespace flock2
