#include "flock2/io/h5md_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "hdf5_handle.hpp"

namespace flock2 {

namespace {

using hdf5::Handle;

}  // namespace

struct H5mdReader::Impl {
  std::filesystem::path path;
  Handle file;
  Handle position, velocity, orientation, angular_velocity;
  std::size_t frames = 0, birds = 0;
  std::vector<long> steps;
  std::vector<double> times;
  H5mdBox box;
  std::string parameters;
  mutable std::vector<double> buffer;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path.string() + ": " + what);
  }
  bool exists(const std::string& name) const {
    // Each path component must exist before the next is asked for.
    std::size_t slash = 0;
    while ((slash = name.find('/', slash + 1)) != std::string::npos) {
      if (H5Lexists(file.get(), name.substr(0, slash).c_str(), H5P_DEFAULT) <= 0) return false;
    }
    return H5Lexists(file.get(), name.c_str(), H5P_DEFAULT) > 0;
  }
  Handle dataset(const std::string& name) const {
    if (!exists(name)) fail("no " + name + " (not an H5MD trajectory flock2 wrote)");
    Handle d(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail("cannot open " + name);
    return d;
  }
  std::vector<hsize_t> dims(const Handle& d, const std::string& name) const {
    Handle space(hdf5::check(H5Dget_space(d.get()), path.string(), name), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail("cannot read the shape of " + name);
    std::vector<hsize_t> out(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), out.data(), nullptr);
    return out;
  }
  // A [frames][birds][columns] value dataset; returns its frame count.
  std::size_t checkValue(const Handle& d, const std::string& name, hsize_t columns) const {
    const std::vector<hsize_t> shape = dims(d, name);
    if (shape.size() != 3 || shape[2] != columns) {
      fail(name + " is not of shape [frames][birds][" + std::to_string(columns) + "]");
    }
    if (birds != 0 && shape[1] != birds) {
      fail(name + " has " + std::to_string(shape[1]) + " birds, position has " +
           std::to_string(birds));
    }
    return std::size_t(shape[0]);
  }
  template <class T>
  std::vector<T> readAll(const std::string& name, hid_t mem_type) const {
    Handle d = dataset(name);
    const std::vector<hsize_t> shape = dims(d, name);
    if (shape.size() != 1) fail(name + " is not one-dimensional");
    std::vector<T> out(static_cast<std::size_t>(shape[0]));
    if (!out.empty() && H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
      fail("cannot read " + name);
    }
    return out;
  }
  void readFrame(const Handle& d, std::size_t k, hsize_t columns, const char* name) const {
    buffer.resize(birds * columns);
    Handle space(hdf5::check(H5Dget_space(d.get()), path.string(), name), H5Sclose);
    const hsize_t start[3] = {hsize_t(k), 0, 0}, count[3] = {1, hsize_t(birds), columns};
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0)
      fail(std::string("cannot select a frame of ") + name);
    Handle mem(hdf5::check(H5Screate_simple(3, count, nullptr), path.string(), name), H5Sclose);
    if (H5Dread(d.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, buffer.data()) < 0)
      fail("cannot read frame " + std::to_string(k) + " of " + name);
  }
};

H5mdReader::H5mdReader(const std::filesystem::path& path, const std::string& group)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  hdf5::QuietErrors quiet;
  if (!std::filesystem::exists(path)) m.fail("no such file");
  if (!isHdf5File(path)) m.fail("not an HDF5 file");
  m.file = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!m.file.valid()) m.fail("cannot open the HDF5 file");
  if (!m.exists("h5md")) m.fail("no /h5md group (not an H5MD file)");
  const std::string base = "particles/" + group + "/";
  m.position = m.dataset(base + "position/value");
  const std::vector<hsize_t> shape = m.dims(m.position, base + "position/value");
  if (shape.size() != 3 || shape[2] != 3) m.fail(base + "position/value is not [frames][N][3]");
  m.birds = std::size_t(shape[1]);
  m.frames = m.checkValue(m.position, base + "position/value", 3);
  m.velocity = m.dataset(base + "velocity/value");
  m.frames = std::min(m.frames, m.checkValue(m.velocity, base + "velocity/value", 3));
  if (m.exists(base + "orientation/value") && m.exists(base + "angular_velocity/value")) {
    m.orientation = m.dataset(base + "orientation/value");
    m.angular_velocity = m.dataset(base + "angular_velocity/value");
    m.frames = std::min(m.frames, m.checkValue(m.orientation, base + "orientation/value", 4));
    m.frames =
        std::min(m.frames, m.checkValue(m.angular_velocity, base + "angular_velocity/value", 3));
  }
  std::vector<std::int64_t> steps =
      m.readAll<std::int64_t>(base + "position/step", H5T_NATIVE_INT64);
  m.times = m.readAll<double>(base + "position/time", H5T_NATIVE_DOUBLE);
  m.frames = std::min({m.frames, steps.size(), m.times.size()});
  m.steps.assign(steps.begin(), steps.begin() + std::ptrdiff_t(m.frames));
  m.times.resize(m.frames);
  if (m.exists(base + "box/edges")) {
    const std::vector<double> edges = m.readAll<double>(base + "box/edges", H5T_NATIVE_DOUBLE);
    if (edges.size() == 3) m.box.edges = Vec3(edges[0], edges[1], edges[2]);
  }
  if (m.exists(base + "box") &&
      H5Aexists_by_name(m.file.get(), (base + "box").c_str(), "boundary", H5P_DEFAULT) > 0) {
    Handle attr(
        H5Aopen_by_name(m.file.get(), (base + "box").c_str(), "boundary", H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    const std::size_t width = H5Tget_size(type.get());
    if (attr.valid() && type.valid() && !H5Tis_variable_str(type.get()) && width > 0) {
      std::vector<char> text(3 * width + 1, '\0');
      if (H5Aread(attr.get(), type.get(), text.data()) >= 0) {
        for (std::size_t a = 0; a < 3; ++a)
          m.box.periodic[a] = std::string(text.data() + a * width,
                                          strnlen(text.data() + a * width, width)) == "periodic";
      }
    }
  }
  if (m.exists("parameters/scene")) {
    Handle d = m.dataset("parameters/scene");
    Handle type(H5Dget_type(d.get()), H5Tclose);
    if (type.valid() && H5Tis_variable_str(type.get()) > 0) {
      char* text = nullptr;
      if (H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &text) >= 0 && text) {
        m.parameters = text;
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, &text);
      }
    }
  }
}

H5mdReader::~H5mdReader() = default;

std::size_t H5mdReader::frames() const {
  return impl_->frames;
}
std::size_t H5mdReader::birds() const {
  return impl_->birds;
}
const std::vector<long>& H5mdReader::steps() const {
  return impl_->steps;
}
const std::vector<double>& H5mdReader::times() const {
  return impl_->times;
}
bool H5mdReader::hasAttitude() const {
  return impl_->orientation.valid();
}
const H5mdBox& H5mdReader::box() const {
  return impl_->box;
}
const std::string& H5mdReader::parameters() const {
  return impl_->parameters;
}
const std::filesystem::path& H5mdReader::path() const {
  return impl_->path;
}

void H5mdReader::read(std::size_t k, FlockSnapshot& out) const {
  const Impl& m = *impl_;
  if (k >= m.frames) {
    throw std::out_of_range(m.path.string() + ": frame " + std::to_string(k) + " of " +
                            std::to_string(m.frames));
  }
  hdf5::QuietErrors quiet;
  if (out.size() != m.birds) out.resize(m.birds);
  auto vectors = [&](const Handle& d, const char* name, std::vector<Vec3>& into) {
    m.readFrame(d, k, 3, name);
    for (std::size_t i = 0; i < m.birds; ++i)
      into[i] = Vec3(m.buffer[3 * i], m.buffer[3 * i + 1], m.buffer[3 * i + 2]);
  };
  vectors(m.position, "position", out.position);
  vectors(m.velocity, "velocity", out.velocity);
  if (m.orientation.valid()) {
    m.readFrame(m.orientation, k, 4, "orientation");
    for (std::size_t i = 0; i < m.birds; ++i) {
      const double* q = &m.buffer[4 * i];
      out.orientation[i] = Quat(q[0], q[1], q[2], q[3]);
    }
    vectors(m.angular_velocity, "angular_velocity", out.angular_velocity);
  } else {
    std::fill(out.orientation.begin(), out.orientation.end(), Quat::Identity());
    std::fill(out.angular_velocity.begin(), out.angular_velocity.end(), Vec3::Zero());
  }
}

bool isHdf5File(const std::filesystem::path& path) {
  static const char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, 8) && std::memcmp(head, kSignature, 8) == 0;
}

}  // namespace flock2
