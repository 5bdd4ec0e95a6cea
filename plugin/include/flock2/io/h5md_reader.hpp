#pragma once
// Reading the H5MD trajectories H5mdWriter writes (io/h5md_writer.hpp has the layout), frame by
// frame, so files larger than memory stream through.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/io/h5md_writer.hpp"

namespace flock2 {

/// Opens an H5MD file and reads particles/<group>: position and velocity (required),
/// orientation and angular_velocity (when present), the box and the step and time of every
/// frame. A file whose writer was killed (a `.partial` file) reads up to its last whole frame:
/// frames() is the fewest frames any of the datasets holds. Throws std::runtime_error naming
/// the file and what is missing or unreadable.
class H5mdReader {
 public:
  explicit H5mdReader(const std::filesystem::path& path, const std::string& group = "birds");
  ~H5mdReader();
  H5mdReader(const H5mdReader&) = delete;
  H5mdReader& operator=(const H5mdReader&) = delete;

  std::size_t frames() const;
  std::size_t birds() const;
  /// The step of every frame (from 0 on, in steps of dt).
  const std::vector<long>& steps() const;
  /// The simulated time of every frame [s].
  const std::vector<double>& times() const;
  /// Whether orientation and angular_velocity are there.
  bool hasAttitude() const;
  const H5mdBox& box() const;
  /// parameters/scene (the resolved scene), or "" if the file has none.
  const std::string& parameters() const;
  /// Reads frame `k` (< frames()) into `out` (resized to birds()); without attitude,
  /// orientations are identity and angular velocities zero.
  void read(std::size_t k, FlockSnapshot& out) const;
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Whether `path` starts with the HDF5 signature (so it is read with H5mdReader, not as CSV).
bool isHdf5File(const std::filesystem::path& path);

}  // namespace flock2
