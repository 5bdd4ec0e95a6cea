// Reading a run's trajectory (trajectory.h5 or trajectory.csv) into NumPy arrays.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <stdexcept>

#include "bindings.hpp"
#include "flock2/io/csv_reader.hpp"
#include "flock2/io/h5md_reader.hpp"

namespace flock2::python {
namespace {

// Arrays of F frames of N birds, filled frame by frame.
struct Frames {
  std::vector<long> step;
  std::vector<double> time;
  std::vector<double> position, velocity, orientation, angular_velocity;  // F x N x {3, 3, 4, 3}
  std::size_t birds = 0;

  void add(long s, double t, const FlockSnapshot& f) {
    step.push_back(s), time.push_back(t);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec3 &p = f.position[i], &v = f.velocity[i], &w = f.angular_velocity[i];
      const Quat& q = f.orientation[i];
      position.insert(position.end(), {p.x(), p.y(), p.z()});
      velocity.insert(velocity.end(), {v.x(), v.y(), v.z()});
      orientation.insert(orientation.end(), {q.w(), q.x(), q.y(), q.z()});
      angular_velocity.insert(angular_velocity.end(), {w.x(), w.y(), w.z()});
    }
  }

  py::dict arrays() const {
    const py::ssize_t f = py::ssize_t(step.size()), n = py::ssize_t(birds);
    auto block = [&](const std::vector<double>& x, py::ssize_t columns) {
      py::array_t<double> a({f, n, columns});
      std::copy(x.begin(), x.end(), a.mutable_data());
      return a;
    };
    py::dict d;
    d["step"] = py::array_t<long>(py::ssize_t(step.size()), step.data());
    d["time"] = py::array_t<double>(py::ssize_t(time.size()), time.data());
    d["position"] = block(position, 3);
    d["velocity"] = block(velocity, 3);
    d["orientation"] = block(orientation, 4);
    d["angular_velocity"] = block(angular_velocity, 3);
    return d;
  }
};

py::dict readH5md(const std::filesystem::path& path, const std::string& group) {
  Frames frames;
  bool attitude = false;
  H5mdBox box;
  std::string parameters;
  {
    py::gil_scoped_release release;
    const H5mdReader h5(path, group);
    frames.birds = h5.birds();
    attitude = h5.hasAttitude();
    box = h5.box();
    parameters = h5.parameters();
    FlockSnapshot f;
    for (std::size_t k = 0; k < h5.frames(); ++k) {
      h5.read(k, f);
      frames.add(h5.steps()[k], h5.times()[k], f);
    }
  }
  py::dict d = frames.arrays();
  if (!attitude) d.attr("pop")("orientation"), d.attr("pop")("angular_velocity");
  d["box_edges"] = py::array_t<double>(3, box.edges.data());
  d["periodic"] = py::cast(std::vector<bool>(box.periodic.begin(), box.periodic.end()));
  d["scene"] = parameters;
  return d;
}

py::dict readCsv(const std::filesystem::path& path) {
  Frames frames;
  {
    py::gil_scoped_release release;
    CsvReader csv(path);
    const int c_step = csv.require("step"), c_time = csv.require("time_s"),
              c_bird = csv.require("bird"), c_x = csv.require("x_m"), c_v = csv.require("vx_mps"),
              c_q = csv.require("qw"), c_w = csv.require("wx_radps");
    std::vector<double> row;
    FlockSnapshot f;
    double step = NAN, time = 0;
    auto flush = [&] {
      if (f.size() == 0) return;
      if (frames.birds == 0) frames.birds = f.size();
      if (f.size() != frames.birds) {
        throw std::runtime_error(path.string() + ": the frame at step " +
                                 std::to_string(long(step)) + " has " + std::to_string(f.size()) +
                                 " birds, the first had " + std::to_string(frames.birds));
      }
      frames.add(long(step), time, f);
      f = FlockSnapshot();
    };
    while (csv.next(row)) {
      auto at = [&](int c) { return row[std::size_t(c)]; };
      if (at(c_step) != step) flush(), step = at(c_step), time = at(c_time);
      if (at(c_bird) != double(f.size())) {
        throw std::runtime_error(path.string() + ":" + std::to_string(csv.line()) + ": bird " +
                                 std::to_string(long(at(c_bird))) + " out of order (expected " +
                                 std::to_string(f.size()) + ")");
      }
      f.position.emplace_back(at(c_x), at(c_x + 1), at(c_x + 2));
      f.velocity.emplace_back(at(c_v), at(c_v + 1), at(c_v + 2));
      f.orientation.emplace_back(at(c_q), at(c_q + 1), at(c_q + 2), at(c_q + 3));
      f.angular_velocity.emplace_back(at(c_w), at(c_w + 1), at(c_w + 2));
    }
    flush();
  }
  return frames.arrays();
}

}  // namespace

void bindTrajectory(py::module_& m) {
  m.def("read_h5md", &readH5md, py::arg("path"), py::arg("group") = "birds");
  m.def("read_csv_trajectory", &readCsv, py::arg("path"));
  m.def("is_hdf5_file", [](const std::filesystem::path& p) { return isHdf5File(p); });
}

}  // namespace flock2::python
