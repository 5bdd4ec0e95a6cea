// Simulation: a SceneRun stepped from Python, its state as NumPy arrays.
#include <omp.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "flock2/analysis/field_observables.hpp"
#include "flock2/scene/scene_world.hpp"

namespace flock2::python {
namespace {

// One run and the lock that keeps two Python threads from using it at once (step() releases the
// GIL, so another thread could otherwise read the state while it changes).
class Simulation {
 public:
  Simulation(const Scene& scene, std::optional<int> threads,
             std::optional<std::filesystem::path> out, double dbvt_margin)
      : threads_(threads.value_or(omp_get_num_procs())), out_(std::move(out)) {
    if (threads_ < 1 || threads_ > 1024) {
      throw py::value_error("threads: expected a thread count from 1 to 1024, got " +
                            std::to_string(threads_) + " (None uses all cores)");
    }
    RunOptions options;
    options.out_dir = out_.value_or(std::filesystem::path());
    options.threads = threads_;
    options.dbvt_margin = dbvt_margin;
    run_ = std::make_unique<SceneRun>(scene, options);
  }

  // Holds the run for one call; another thread's call meanwhile is an error, not a wait.
  class Use {
   public:
    explicit Use(Simulation& s) : lock_(s.busy_, std::try_to_lock) {
      if (!lock_.owns_lock()) {
        throw std::runtime_error(
            "this Simulation is stepping in another thread; use it from one thread, or wait "
            "for its step() to return");
      }
    }

   private:
    std::unique_lock<std::mutex> lock_;
  };

  SceneRun& run() { return *run_; }
  int threads() const { return threads_; }
  const std::optional<std::filesystem::path>& out() const { return out_; }

 private:
  std::mutex busy_;
  int threads_;
  std::optional<std::filesystem::path> out_;
  std::unique_ptr<SceneRun> run_;
};

py::dict rowDict(const std::vector<std::string>& names, const std::vector<double>& values) {
  py::dict d;
  for (std::size_t c = 0; c < names.size() && c < values.size(); ++c)
    d[names[c].c_str()] = values[c];
  return d;
}

// A fresh (N, columns) array filled by fill(i, row pointer) for every bird.
template <class F>
py::array_t<double> perBird(const Flock& flock, std::size_t columns, F fill) {
  py::array_t<double> a({py::ssize_t(flock.size()), py::ssize_t(columns)});
  double* out = a.mutable_data();
  for (std::size_t i = 0; i < flock.size(); ++i) fill(flock.telemetry(i), out + i * columns);
  return a;
}

void put(double* out, const Vec3& v) {
  out[0] = v.x(), out[1] = v.y(), out[2] = v.z();
}

}  // namespace

py::dict resultDict(const RunResult& r) {
  py::dict d;
  d["steps"] = r.steps;
  d["interrupted"] = r.interrupted;
  d["wall_s"] = r.wall_seconds;
  d["step_s"] = r.step_seconds;
  d["spectral_events"] = r.spectral_events;
  d["event_energy"] = r.event_energy;
  d["low_band_energy"] = r.low_band_energy;
  d["high_band_energy"] = r.high_band_energy;
  d["obstacle_collisions"] = r.obstacle_collisions;
  d["ground_collisions"] = r.ground_collisions;
  d["catches"] = r.catches;
  d["strikes"] = r.strikes;
  d["frames"] = r.frames;
  py::dict energy;
  energy["P_lift_W"] = r.energy.lift;
  energy["P_drag_W"] = r.energy.drag;
  energy["P_accel_W"] = r.energy.accel;
  energy["P_turn_W"] = r.energy.turn;
  energy["P_mech_W"] = r.energy.mech;
  energy["speed_mps"] = r.energy.speed;
  energy["induced_turn_W"] = r.energy.induced_turn;
  d["energy"] = energy;
  return d;
}

// A property returning a read-only (N, 3) view of one per-bird Vec3 array of the state, valid
// until the next step.
static auto vec3View(std::vector<Vec3> FlockSnapshot::*member) {
  return [member](py::object self) {
    Simulation& s = self.cast<Simulation&>();
    Simulation::Use use(s);
    const std::vector<Vec3>& v = s.run().state().*member;
    return readOnlyView(v.data()->data(), v.size(), 3, sizeof(Vec3), self);
  };
}

void bindSimulation(py::module_& m) {
  using S = Simulation;
  py::class_<S>(m, "Simulation", "A scene flown step by step (flock2.Simulation documents it).")
      .def(py::init<const Scene&, std::optional<int>, std::optional<std::filesystem::path>,
                    double>(),
           py::arg("scene"), py::arg("threads") = py::none(), py::arg("out") = py::none(),
           py::arg("dbvt_margin") = 0.5)
      .def(
          "step",
          [](S& s, long n) {
            S::Use use(s);
            stepReleasingGil(s.run(), n);
          },
          py::arg("n") = 1)
      .def_property_readonly("time",
                             [](S& s) {
                               S::Use use(s);
                               return s.run().time();
                             })
      .def_property_readonly("steps",
                             [](S& s) {
                               S::Use use(s);
                               return s.run().stepsFlown();
                             })
      .def_property_readonly("planned_steps",
                             [](S& s) {
                               S::Use use(s);
                               return s.run().plannedSteps();
                             })
      .def_property_readonly("bird_count",
                             [](S& s) {
                               S::Use use(s);
                               return s.run().flock().size();
                             })
      .def_property_readonly("recording",
                             [](S& s) {
                               S::Use use(s);
                               return s.run().recording();
                             })
      .def_property_readonly("finished",
                             [](S& s) {
                               S::Use use(s);
                               return s.run().finished();
                             })
      .def_property_readonly("threads", &S::threads)
      .def_property_readonly("out", &S::out)
      .def_property_readonly("scene",
                             [](S& s) {
                               S::Use use(s);
                               return s.run().scene();
                             })
      .def_property_readonly("positions", vec3View(&FlockSnapshot::position))
      .def_property_readonly("velocities", vec3View(&FlockSnapshot::velocity))
      .def_property_readonly("angular_velocities", vec3View(&FlockSnapshot::angular_velocity))
      .def_property_readonly("orientations",
                             [](S& s) {
                               S::Use use(s);
                               const FlockSnapshot& st = s.run().state();
                               py::array_t<double> a({py::ssize_t(st.size()), py::ssize_t(4)});
                               double* out = a.mutable_data();
                               for (std::size_t i = 0; i < st.size(); ++i) {
                                 const Quat& q = st.orientation[i];
                                 out[4 * i] = q.w(), out[4 * i + 1] = q.x();
                                 out[4 * i + 2] = q.y(), out[4 * i + 3] = q.z();
                               }
                               return a;
                             })
      .def_property_readonly(
          "visible_counts",
          [](py::object self) -> py::array {
            S& s = self.cast<S&>();
            S::Use use(s);
            const Neighbourhood& nb = s.run().flock().neighbourhood();
            const std::size_t n = s.run().flock().size();
            if (nb.visible.size() != n) {  // before the first step, or no neighbour search
              py::array_t<std::int32_t> zeros(static_cast<py::ssize_t>(n));
              std::fill(zeros.mutable_data(), zeros.mutable_data() + n, 0);
              return zeros;
            }
            py::array a(py::dtype::of<std::int32_t>(), {py::ssize_t(n)},
                        {py::ssize_t(sizeof(std::int32_t))}, nb.visible.data(), self);
            makeReadOnly(a);
            return a;
          })
      .def_property_readonly(
          "boundary_flags",
          [](py::object self) -> py::array {
            S& s = self.cast<S&>();
            S::Use use(s);
            const std::span<const std::uint8_t> flags = s.run().instance().boundaryActive();
            const std::size_t n = s.run().flock().size();
            if (flags.size() != n) {  // before the first step, or the Reynolds model
              py::array_t<bool> none(static_cast<py::ssize_t>(n));
              std::fill(none.mutable_data(), none.mutable_data() + n, false);
              return none;
            }
            py::array a(py::dtype::of<bool>(), {py::ssize_t(n)}, {py::ssize_t(1)}, flags.data(),
                        self);
            makeReadOnly(a);
            return a;
          })
      .def_property_readonly(
          "lift",
          [](S& s) {
            S::Use use(s);
            return perBird(s.run().flock(), 3,
                           [](const BirdTelemetry& t, double* o) { put(o, t.flight.aero.lift); });
          })
      .def_property_readonly(
          "drag",
          [](S& s) {
            S::Use use(s);
            return perBird(s.run().flock(), 3,
                           [](const BirdTelemetry& t, double* o) { put(o, t.flight.aero.drag); });
          })
      .def_property_readonly(
          "thrust",
          [](S& s) {
            S::Use use(s);
            return perBird(s.run().flock(), 3,
                           [](const BirdTelemetry& t, double* o) { put(o, t.flight.aero.thrust); });
          })
      .def_property_readonly("turn_demand",
                             [](S& s) {
                               S::Use use(s);
                               return perBird(s.run().flock(), 2,
                                              [](const BirdTelemetry& t, double* o) {
                                                o[0] = t.demand.yaw, o[1] = t.demand.pitch;
                                              });
                             })
      .def_property_readonly("angular_accelerations",
                             [](S& s) {
                               S::Use use(s);
                               return perBird(s.run().flock(), 3,
                                              [](const BirdTelemetry& t, double* o) {
                                                put(o, t.angular_acceleration);
                                              });
                             })
      .def("metrics",
           [](S& s) {
             S::Use use(s);
             return rowDict(s.run().seriesColumnNames(), s.run().seriesRow());
           })
      .def("observables",
           [](S& s) {
             S::Use use(s);
             return rowDict(observableColumns(), s.run().observablesRow());
           })
      .def("close",
           [](S& s) {
             S::Use use(s);
             return resultDict(s.run().finish());
           })
      .def_property_readonly("result", [](S& s) {
        S::Use use(s);
        return resultDict(s.run().result());
      });
}

}  // namespace flock2::python
