#include "flock2/run/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "flock2/scene/scene_loader.hpp"

namespace flock2 {
namespace {

constexpr char kMagic[8] = {'F', 'L', 'O', 'C', 'K', '2', 'C', 'K'};

std::uint64_t fnv1a(const unsigned char* data, std::size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// Writes all of `bytes` to `fd`, or throws naming `path`.
void writeAll(int fd, const unsigned char* bytes, std::size_t size,
              const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw std::runtime_error(path.string() + ": cannot write the checkpoint (" + why + ")");
    }
    done += std::size_t(n);
  }
}

}  // namespace

std::uint64_t sceneHash(const Scene& scene) {
  std::istringstream in(resolvedSceneToml(scene));
  std::string kept;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '#') continue;
    kept += line;
    kept += '\n';
  }
  return fnv1a(reinterpret_cast<const unsigned char*>(kept.data()), kept.size());
}

std::uint64_t writeCheckpoint(const std::filesystem::path& dir, const CheckpointHeader& header,
                              const std::vector<unsigned char>& payload) {
  StateWriter head;
  for (const char c : kMagic) head.put(c);
  head.put(header.format);
  head.put(header.scene_hash);
  head.put(header.step);
  head.put(std::uint64_t(payload.size()));
  head.put(fnv1a(payload.data(), payload.size()));
  head.putString(header.commit);
  const std::filesystem::path file = dir / kCheckpointFile;
  const std::filesystem::path partial = file.string() + ".partial";
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(partial.string() + ": cannot write the checkpoint (" +
                             std::strerror(errno) + ")");
  }
  writeAll(fd, head.bytes().data(), head.bytes().size(), partial);
  writeAll(fd, payload.data(), payload.size(), partial);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    throw std::runtime_error(partial.string() + ": cannot write the checkpoint (" +
                             std::strerror(errno) + ")");
  }
  std::error_code ec;
  if (std::filesystem::exists(file)) {
    std::filesystem::rename(file, dir / kPreviousCheckpointFile, ec);
    if (ec) throw std::runtime_error(file.string() + ": cannot keep it (" + ec.message() + ")");
  }
  std::filesystem::rename(partial, file, ec);
  if (ec)
    throw std::runtime_error(file.string() + ": cannot rename into place (" + ec.message() + ")");
  return head.bytes().size() + payload.size();
}

LoadedCheckpoint readCheckpointFile(const std::filesystem::path& file, std::uint64_t scene_hash) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw CheckpointError(file.string() +
                          ": no checkpoint to resume from (a run writes one every "
                          "output.checkpoint_every and when it is interrupted)");
  }
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in),
                                         std::istreambuf_iterator<char>()};
  const std::string what = file.string();
  StateReader r(bytes.data(), bytes.size(), what);
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw CheckpointError(what + ": not a flock2 checkpoint (it does not begin with FLOCK2CK)");
  }
  for (std::size_t i = 0; i < sizeof kMagic; ++i) r.get<char>();
  LoadedCheckpoint c;
  c.path = file;
  c.header.format = r.get<std::uint32_t>();
  if (c.header.format != kCheckpointFormat) {
    throw CheckpointError(what + ": checkpoint format version " + std::to_string(c.header.format) +
                          ", but this flock2 reads version " + std::to_string(kCheckpointFormat) +
                          ": resume it with the flock2 that wrote it, or run from the start");
  }
  c.header.scene_hash = r.get<std::uint64_t>();
  if (c.header.scene_hash != scene_hash) {
    throw CheckpointError(what + ": the checkpoint belongs to another scene (scene hash " +
                          hex(c.header.scene_hash) + ", the run's scene.toml has " +
                          hex(scene_hash) +
                          "): resume it in the folder it was written in, with its scene.toml "
                          "unchanged");
  }
  c.header.step = r.get<std::int64_t>();
  const auto size = r.get<std::uint64_t>();
  const auto checksum = r.get<std::uint64_t>();
  c.header.commit = r.getString();
  const std::size_t head = bytes.size() - r.remaining();
  if (r.remaining() != size) {
    throw CheckpointError(what + ": truncated checkpoint: " + std::to_string(r.remaining()) +
                          " bytes of state where the header says " + std::to_string(size) +
                          "; resume from the other checkpoint or run from the start");
  }
  c.payload.assign(bytes.begin() + std::ptrdiff_t(head), bytes.end());
  if (fnv1a(c.payload.data(), c.payload.size()) != checksum) {
    throw CheckpointError(what +
                          ": corrupt checkpoint: the checksum of its state does not "
                          "match the header; resume from the other checkpoint or run from the "
                          "start");
  }
  return c;
}

LoadedCheckpoint readCheckpoint(const std::filesystem::path& dir, std::uint64_t scene_hash) {
  const std::filesystem::path latest = dir / kCheckpointFile;
  const std::filesystem::path previous = dir / kPreviousCheckpointFile;
  try {
    return readCheckpointFile(latest, scene_hash);
  } catch (const CheckpointError& e) {
    // Only damage falls back: a checkpoint of another scene or version is refused as it is.
    const std::string why = e.what();
    const bool damaged =
        why.find("truncated") != std::string::npos || why.find("corrupt") != std::string::npos;
    if (!damaged || !std::filesystem::exists(previous)) throw;
    LoadedCheckpoint c = readCheckpointFile(previous, scene_hash);
    c.note = why + "; resumed from " + previous.string() + " instead";
    return c;
  }
}

}  // namespace flock2
