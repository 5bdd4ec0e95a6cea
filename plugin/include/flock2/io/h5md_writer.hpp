#pragma once
// Bird trajectories in HDF5, in the H5MD layout (H5MD 1.1, the HDF5 convention of
// molecular-dynamics codes; de Buyl, Colberg and Hoefling 2014, Comp. Phys. Comm. 185, 1546):
//
//   /h5md                      version = [1, 1]
//     author                   name
//     creator                  name = "flock2", version
//     modules/units            version = [1, 0], system = "SI"
//   /particles/<group>         (group "birds": every bird of the scene, bird i at index i)
//     box                      dimension = 3, boundary = ["periodic"|"none"] x 3
//       edges: float64[3]      world.max - world.min, unit "m"
//     species: int32[N]        the bird's [[flock]] entry
//     position/                step: int64[F], time: float64[F] (unit "s"),
//                              value: float64[F][N][3], unit "m"
//     velocity/value           float64[F][N][3], unit "m s-1"
//     orientation/value        float64[F][N][4], w x y z: unit quaternion body -> world
//     angular_velocity/value   float64[F][N][3], world frame, unit "rad s-1"
//   /parameters/scene          the resolved scene (TOML text)
//
// velocity, orientation and angular_velocity share position's step and time (hard links).
// Every value dataset is chunked one frame per chunk, shuffled and deflate-compressed; the
// values are the doubles the CSV trajectory prints with 10 digits, unrounded.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "flock2/bullet/flock_snapshot.hpp"

namespace flock2 {

/// The simulation box of particles/<group>/box.
struct H5mdBox {
  Vec3 edges{200.0, 150.0, 200.0};  ///< edge lengths [m]; "none" axes: placeholders
  std::array<bool, 3> periodic{};   ///< per axis x, y, z: "periodic" or "none"
};

/// What an H5MD trajectory file holds besides its frames.
struct H5mdInfo {
  std::string group = "birds";     ///< particles/<group>
  std::string author = "unknown";  ///< h5md/author name (H5MD requires one)
  std::string creator_version;     ///< h5md/creator version, e.g. "0.1.0 (commit 1a2b3c)"
  H5mdBox box;
  std::vector<std::int32_t> species;  ///< one per bird (particles/<group>/species); empty: none
  std::string parameters;             ///< parameters/scene text; empty: no parameters group
  int deflate = 4;                    ///< gzip level of the value datasets, 0 (off) to 9
};

/// Writes an H5MD trajectory frame by frame. The file is created as `<path>.partial` and renamed
/// to `path` by close() (or the destructor), like CsvWriter. Each frame() ends with H5Fflush, so
/// the file on disk always holds whole frames: a run that is killed leaves a .partial file that
/// reads up to its last whole frame. Throws std::runtime_error naming the file if it cannot be
/// created or written, or if HDF5 has no deflate filter.
class H5mdWriter {
 public:
  H5mdWriter(const std::filesystem::path& path, std::size_t birds, const H5mdInfo& info);
  /// Continues the trajectory an earlier run of `birds` birds wrote at `path` (its
  /// `<path>.partial`, or `path` renamed back to that): every dataset of particles/`group` that
  /// grows with the frames is cut back to `frames` frames (where the run stood at its
  /// checkpoint) and frames are appended from there; the rest of the file is kept. Throws
  /// CheckpointError when the file is missing, cannot be opened or holds fewer frames.
  H5mdWriter(const std::filesystem::path& path, std::size_t birds, const std::string& group,
             std::size_t frames);
  ~H5mdWriter();
  H5mdWriter(const H5mdWriter&) = delete;
  H5mdWriter& operator=(const H5mdWriter&) = delete;

  /// Appends the frame of `state` (one entry per bird) at `step`, simulated `time` [s], and
  /// flushes the file (its own buffers are made once, in the constructor).
  void frame(long step, double time, const FlockSnapshot& state);
  /// Closes the file and renames it to its final name. Idempotent.
  void close();
  /// Frames written so far.
  std::size_t frames() const;
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flock2
