#pragma once
// The checkpoint file of a run: a versioned binary header (format version, scene hash, step,
// the payload's size and checksum, the program's commit) and the run's state as the payload.
// Written by a temporary name and a rename; the previous checkpoint is kept beside it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "flock2/io/state_stream.hpp"
#include "flock2/scene/scene.hpp"

namespace flock2 {

/// The version of the checkpoint format this build writes and reads. A change to what any part
/// saves (a new field, another order) raises it.
inline constexpr std::uint32_t kCheckpointFormat = 3;

/// The latest checkpoint of a run folder.
inline constexpr const char* kCheckpointFile = "checkpoint.bin";
/// The one before it, kept until the next is written.
inline constexpr const char* kPreviousCheckpointFile = "checkpoint-previous.bin";

/// What a checkpoint's header says.
struct CheckpointHeader {
  std::uint32_t format = kCheckpointFormat;  ///< the format version it was written in
  std::uint64_t scene_hash = 0;              ///< sceneHash() of the run's scene
  std::int64_t step = 0;                     ///< steps flown when it was written
  std::string commit;                        ///< the git commit of the program that wrote it
};

/// A checkpoint read back: its header, its payload and where it came from.
struct LoadedCheckpoint {
  CheckpointHeader header;
  std::vector<unsigned char> payload;
  std::filesystem::path path;
  /// Set when the latest checkpoint could not be used and the previous one was: why.
  std::string note;
};

/// A fingerprint of the scene a run flies: FNV-1a (64 bits) of its resolved TOML without the
/// comment lines (which carry the program version and the command line, not the scene).
std::uint64_t sceneHash(const Scene& scene);

/// Writes `header` and `payload` as `dir`/checkpoint.bin: first into checkpoint.bin.partial
/// (flushed to disk), then the current checkpoint.bin becomes checkpoint-previous.bin and the
/// new file is renamed into place, so a crash at any moment leaves at least one whole
/// checkpoint. Returns the file's size [bytes]. Throws std::runtime_error when it cannot write.
std::uint64_t writeCheckpoint(const std::filesystem::path& dir, const CheckpointHeader& header,
                              const std::vector<unsigned char>& payload);

/// Reads `dir`'s latest checkpoint and checks it belongs to a scene with hash `scene_hash` and
/// to this format version; a latest checkpoint that is truncated or corrupt gives way to the
/// previous one (LoadedCheckpoint::note says so). Throws CheckpointError naming what is wrong:
/// no checkpoint, not a checkpoint, another format version, another scene (both hashes), cut
/// short (the sizes), or a checksum mismatch.
LoadedCheckpoint readCheckpoint(const std::filesystem::path& dir, std::uint64_t scene_hash);

/// Reads one checkpoint file with the checks of readCheckpoint(), without a fallback.
LoadedCheckpoint readCheckpointFile(const std::filesystem::path& file, std::uint64_t scene_hash);

}  // namespace flock2
