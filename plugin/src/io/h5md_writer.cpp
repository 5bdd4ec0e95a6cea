#include "flock2/io/h5md_writer.hpp"

#include "flock2/io/state_stream.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "hdf5_handle.hpp"

namespace flock2 {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written as N x 3 doubles");

namespace {

using hdf5::Handle;

// One time-dependent element's value dataset: [frames][N][columns] doubles.
struct Element {
  Handle dataset;
  hsize_t columns = 0;
};

}  // namespace

struct H5mdWriter::Impl {
  Impl(const std::filesystem::path& file, std::size_t n)
      : path(file), partial(file.string() + ".partial"), birds(n), quaternions(4 * n) {}

  std::filesystem::path path, partial;
  std::size_t birds = 0;
  Handle file;
  Handle dataset_props;  // object creation: no time stamps, so equal runs give equal files
  Element position, velocity, orientation, angular_velocity;
  Handle step, time;
  std::vector<double> quaternions;  // N x 4, w x y z
  std::size_t frames = 0;

  std::string where() const { return partial.string(); }
  hid_t check(hid_t id, const char* what) const { return hdf5::check(id, where(), what); }
  void check(herr_t rc, const char* what) const {
    if (rc < 0) throw std::runtime_error(where() + ": " + what);
  }

  // A group without time stamps.
  Handle group(hid_t parent, const char* name) {
    Handle gcpl(check(H5Pcreate(H5P_GROUP_CREATE), "group properties"), H5Pclose);
    check(H5Pset_obj_track_times(gcpl.get(), false), "group properties");
    return Handle(check(H5Gcreate2(parent, name, H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), name),
                  H5Gclose);
  }

  void stringAttribute(hid_t object, const char* name, const std::string& value,
                       bool variable = false) {
    Handle type(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
    check(H5Tset_size(type.get(), variable ? H5T_VARIABLE : std::max<std::size_t>(1, value.size())),
          "string type");
    check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "string type");
    check(H5Tset_cset(type.get(), H5T_CSET_ASCII), "string type");
    Handle space(check(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
    Handle attr(
        check(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    if (variable) {
      const char* text = value.c_str();
      check(H5Awrite(attr.get(), type.get(), &text), name);
    } else {
      std::string padded = value;
      padded.resize(std::max<std::size_t>(1, value.size()), '\0');
      check(H5Awrite(attr.get(), type.get(), padded.data()), name);
    }
  }

  void unit(hid_t object, const char* unit) { stringAttribute(object, "unit", unit, true); }

  void intAttribute(hid_t object, const char* name, std::initializer_list<int> values,
                    bool scalar = false) {
    const hsize_t n = values.size();
    Handle space(
        check(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), "dataspace"),
        H5Sclose);
    Handle attr(
        check(H5Acreate2(object, name, H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    const std::vector<int> v(values);
    check(H5Awrite(attr.get(), H5T_NATIVE_INT, v.data()), name);
  }

  // A growing dataset of `type` with one frame's shape `frame` (after the frames dimension).
  Handle growing(hid_t parent, const char* name, hid_t type, std::vector<hsize_t> frame,
                 bool compress, int deflate) {
    std::vector<hsize_t> dims = {0}, max = {H5S_UNLIMITED}, chunk = {compress ? 1u : 1024u};
    for (hsize_t d : frame) dims.push_back(d), max.push_back(d), chunk.push_back(d);
    Handle space(check(H5Screate_simple(int(dims.size()), dims.data(), max.data()), "dataspace"),
                 H5Sclose);
    Handle dcpl(check(H5Pcopy(dataset_props.get()), "dataset properties"), H5Pclose);
    check(H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data()), "chunks");
    if (compress && deflate > 0) {
      check(H5Pset_shuffle(dcpl.get()), "shuffle filter");
      check(H5Pset_deflate(dcpl.get(), unsigned(deflate)), "deflate filter");
    }
    return Handle(
        check(H5Dcreate2(parent, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
              name),
        H5Dclose);
  }

  // particles/<group>/<name>/{step,time,value}; step and time are position's, hard-linked.
  Element element(hid_t particles, const char* name, hsize_t columns, const char* unit_text,
                  int deflate) {
    Handle g = group(particles, name);
    Element e;
    e.columns = columns;
    e.dataset = growing(g.get(), "value", H5T_IEEE_F64LE, {hsize_t(birds), columns}, true, deflate);
    if (unit_text) unit(e.dataset.get(), unit_text);
    if (!step.valid()) {
      step = growing(g.get(), "step", H5T_STD_I64LE, {}, false, 0);
      time = growing(g.get(), "time", H5T_IEEE_F64LE, {}, false, 0);
      unit(time.get(), "s");
    } else {
      check(H5Lcreate_hard(step.get(), ".", g.get(), "step", H5P_DEFAULT, H5P_DEFAULT), "step");
      check(H5Lcreate_hard(time.get(), ".", g.get(), "time", H5P_DEFAULT, H5P_DEFAULT), "time");
    }
    return e;
  }

  // Appends `row` (count values per frame) to a growing dataset with `rank` dimensions.
  void append(hid_t dataset, int rank, const hsize_t* frame_dims, hid_t mem_type, const void* row) {
    hsize_t dims[3] = {hsize_t(frames) + 1, 0, 0}, start[3] = {hsize_t(frames), 0, 0},
            count[3] = {1, 0, 0};
    for (int d = 1; d < rank; ++d) dims[d] = count[d] = frame_dims[d - 1];
    check(H5Dset_extent(dataset, dims), "cannot grow a dataset");
    Handle file_space(check(H5Dget_space(dataset), "dataspace"), H5Sclose);
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          "frame selection");
    Handle mem_space(check(H5Screate_simple(rank, count, nullptr), "dataspace"), H5Sclose);
    check(H5Dwrite(dataset, mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, row),
          "cannot write a frame");
  }

  void append(const Element& e, const double* values) {
    const hsize_t frame_dims[2] = {hsize_t(birds), e.columns};
    append(e.dataset.get(), 3, frame_dims, H5T_NATIVE_DOUBLE, values);
  }
};

H5mdWriter::H5mdWriter(const std::filesystem::path& path, std::size_t birds, const H5mdInfo& info)
    : impl_(std::make_unique<Impl>(path, birds)) {
  Impl& m = *impl_;
  hdf5::QuietErrors quiet;
  if (info.deflate < 0 || info.deflate > 9) {
    throw std::invalid_argument(path.string() + ": deflate level " + std::to_string(info.deflate) +
                                " is not in 0..9");
  }
  if (info.deflate > 0 && H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) {
    throw std::runtime_error(path.string() +
                             ": this HDF5 library has no deflate filter (install Debian's "
                             "libhdf5-dev, which has it)");
  }
  Handle fcpl(m.check(H5Pcreate(H5P_FILE_CREATE), "file properties"), H5Pclose);
  m.check(H5Pset_obj_track_times(fcpl.get(), false), "file properties");
  m.file = Handle(H5Fcreate(m.partial.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose);
  if (!m.file.valid()) {
    throw std::runtime_error(path.string() + ": cannot create the HDF5 file " + m.partial.string() +
                             " (is the folder writable?)");
  }
  m.dataset_props = Handle(m.check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
  m.check(H5Pset_obj_track_times(m.dataset_props.get(), false), "dataset properties");
  m.check(H5Pset_fill_time(m.dataset_props.get(), H5D_FILL_TIME_NEVER), "dataset properties");

  {  // /h5md: version, author, creator, the units module
    Handle h5md = m.group(m.file.get(), "h5md");
    m.intAttribute(h5md.get(), "version", {1, 1});
    Handle author = m.group(h5md.get(), "author");
    m.stringAttribute(author.get(), "name", info.author);
    Handle creator = m.group(h5md.get(), "creator");
    m.stringAttribute(creator.get(), "name", "flock2");
    m.stringAttribute(creator.get(), "version", info.creator_version);
    Handle modules = m.group(h5md.get(), "modules");
    Handle units = m.group(modules.get(), "units");
    m.intAttribute(units.get(), "version", {1, 0});
    m.stringAttribute(units.get(), "system", "SI", true);
  }
  Handle particles_root = m.group(m.file.get(), "particles");
  Handle particles = m.group(particles_root.get(), info.group.c_str());
  {  // box: dimension, boundary, edges
    Handle box = m.group(particles.get(), "box");
    m.intAttribute(box.get(), "dimension", {3}, true);
    const hsize_t three = 3;
    Handle type(m.check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
    constexpr std::size_t kWidth = sizeof("periodic");  // the longer of the two, with its 0
    m.check(H5Tset_size(type.get(), kWidth), "string type");
    m.check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "string type");
    Handle space(m.check(H5Screate_simple(1, &three, nullptr), "dataspace"), H5Sclose);
    Handle attr(m.check(H5Acreate2(box.get(), "boundary", type.get(), space.get(), H5P_DEFAULT,
                                   H5P_DEFAULT),
                        "boundary"),
                H5Aclose);
    char text[3][kWidth] = {};
    for (int a = 0; a < 3; ++a)
      std::snprintf(text[a], kWidth, "%s", info.box.periodic[std::size_t(a)] ? "periodic" : "none");
    m.check(H5Awrite(attr.get(), type.get(), text), "boundary");
    Handle edges(m.check(H5Dcreate2(box.get(), "edges", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                    m.dataset_props.get(), H5P_DEFAULT),
                         "edges"),
                 H5Dclose);
    m.check(H5Dwrite(edges.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                     info.box.edges.data()),
            "edges");
    m.unit(edges.get(), "m");
  }
  if (!info.species.empty()) {
    if (info.species.size() != birds) {
      throw std::invalid_argument(path.string() + ": " + std::to_string(info.species.size()) +
                                  " species for " + std::to_string(birds) + " birds");
    }
    const hsize_t n = birds;
    Handle space(m.check(H5Screate_simple(1, &n, nullptr), "dataspace"), H5Sclose);
    Handle species(m.check(H5Dcreate2(particles.get(), "species", H5T_STD_I32LE, space.get(),
                                      H5P_DEFAULT, m.dataset_props.get(), H5P_DEFAULT),
                           "species"),
                   H5Dclose);
    m.check(H5Dwrite(species.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                     info.species.data()),
            "species");
  }
  m.position = m.element(particles.get(), "position", 3, "m", info.deflate);
  m.velocity = m.element(particles.get(), "velocity", 3, "m s-1", info.deflate);
  m.orientation = m.element(particles.get(), "orientation", 4, nullptr, info.deflate);
  m.angular_velocity = m.element(particles.get(), "angular_velocity", 3, "rad s-1", info.deflate);
  if (!info.parameters.empty()) {
    Handle parameters = m.group(m.file.get(), "parameters");
    Handle type(m.check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
    m.check(H5Tset_size(type.get(), H5T_VARIABLE), "string type");
    m.check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string type");
    Handle space(m.check(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
    // Its own properties: HDF5 refuses "never fill" for variable-length strings.
    Handle dcpl(m.check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
    m.check(H5Pset_obj_track_times(dcpl.get(), false), "dataset properties");
    Handle scene(m.check(H5Dcreate2(parameters.get(), "scene", type.get(), space.get(), H5P_DEFAULT,
                                    dcpl.get(), H5P_DEFAULT),
                         "parameters/scene"),
                 H5Dclose);
    const char* text = info.parameters.c_str();
    m.check(H5Dwrite(scene.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &text),
            "parameters/scene");
  }
  m.check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), "cannot flush");
}

H5mdWriter::H5mdWriter(const std::filesystem::path& path, std::size_t birds,
                       const std::string& group, std::size_t frames)
    : impl_(std::make_unique<Impl>(path, birds)) {
  Impl& m = *impl_;
  hdf5::QuietErrors quiet;
  std::error_code ec;
  if (!std::filesystem::exists(m.partial) && std::filesystem::exists(path)) {
    std::filesystem::rename(path, m.partial, ec);
    if (ec) throw std::runtime_error(path.string() + ": cannot reopen (" + ec.message() + ")");
  }
  m.file = Handle(H5Fopen(m.partial.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  if (!m.file.valid()) {
    throw CheckpointError(path.string() +
                          " is missing or not HDF5: the trajectory cannot be continued from the "
                          "checkpoint; run from the start");
  }
  const std::string base = "/particles/" + group + "/";
  const auto open = [&](const std::string& name) {
    return Handle(m.check(H5Dopen2(m.file.get(), (base + name).c_str(), H5P_DEFAULT), name.c_str()),
                  H5Dclose);
  };
  m.position = {open("position/value"), 3};
  m.velocity = {open("velocity/value"), 3};
  m.orientation = {open("orientation/value"), 4};
  m.angular_velocity = {open("angular_velocity/value"), 3};
  m.step = open("position/step");  // every element's step and time are this one, hard-linked
  m.time = open("position/time");
  hsize_t have = 0;
  {
    Handle space(m.check(H5Dget_space(m.step.get()), "dataspace"), H5Sclose);
    m.check(H5Sget_simple_extent_dims(space.get(), &have, nullptr), "dataspace");
  }
  if (have < frames) {
    throw CheckpointError(path.string() + " has " + std::to_string(have) +
                          " frames where the checkpoint expects at least " +
                          std::to_string(frames) +
                          ": the run's files were changed after it; run from the start");
  }
  for (const Element* e : {&m.position, &m.velocity, &m.orientation, &m.angular_velocity}) {
    const hsize_t dims[3] = {hsize_t(frames), hsize_t(birds), e->columns};
    m.check(H5Dset_extent(e->dataset.get(), dims), "cannot cut a dataset back");
  }
  const hsize_t dims = frames;
  m.check(H5Dset_extent(m.step.get(), &dims), "cannot cut a dataset back");
  m.check(H5Dset_extent(m.time.get(), &dims), "cannot cut a dataset back");
  m.frames = frames;
  m.check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), "cannot flush");
}

H5mdWriter::~H5mdWriter() {
  try {
    close();
  } catch (...) {
  }
}

void H5mdWriter::frame(long step, double time, const FlockSnapshot& state) {
  Impl& m = *impl_;
  if (!m.file.valid()) throw std::logic_error(m.path.string() + ": frame() after close()");
  if (state.size() != m.birds) {
    throw std::invalid_argument(m.path.string() + ": a frame of " + std::to_string(state.size()) +
                                " birds in a file of " + std::to_string(m.birds));
  }
  hdf5::QuietErrors quiet;
  for (std::size_t i = 0; i < m.birds; ++i) {
    const Quat& q = state.orientation[i];
    double* out = &m.quaternions[4 * i];
    out[0] = q.w(), out[1] = q.x(), out[2] = q.y(), out[3] = q.z();
  }
  m.append(m.position, state.position.data()->data());
  m.append(m.velocity, state.velocity.data()->data());
  m.append(m.orientation, m.quaternions.data());
  m.append(m.angular_velocity, state.angular_velocity.data()->data());
  const std::int64_t s = step;
  m.append(m.step.get(), 1, nullptr, H5T_NATIVE_INT64, &s);
  m.append(m.time.get(), 1, nullptr, H5T_NATIVE_DOUBLE, &time);
  ++m.frames;
  m.check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), "cannot flush");
}

void H5mdWriter::close() {
  Impl& m = *impl_;
  if (!m.file.valid()) return;
  hdf5::QuietErrors quiet;
  m.position = {}, m.velocity = {}, m.orientation = {}, m.angular_velocity = {};
  m.step.reset(), m.time.reset(), m.dataset_props.reset();
  if (m.file.reset() < 0) throw std::runtime_error(m.partial.string() + ": cannot close");
  std::error_code ec;
  std::filesystem::rename(m.partial, m.path, ec);
  if (ec) {
    throw std::runtime_error(m.path.string() + ": cannot rename into place (" + ec.message() + ")");
  }
}

std::size_t H5mdWriter::frames() const {
  return impl_->frames;
}

const std::filesystem::path& H5mdWriter::path() const {
  return impl_->path;
}

}  // namespace flock2
