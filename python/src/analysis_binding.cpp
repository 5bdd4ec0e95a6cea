// The analysis functions on NumPy arrays: field observables, flock metrics, the spectrum of
// angular accelerations and its spectral events.
#include <pybind11/stl.h>

#include <stdexcept>

#include "bindings.hpp"
#include "flock2/analysis/field_observables.hpp"
#include "flock2/analysis/flock_metrics.hpp"
#include "flock2/analysis/spectrum.hpp"

namespace flock2::python {
namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (N, 3) array as Vec3s.
std::vector<Vec3> vectors(const Doubles& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw py::value_error(std::string(name) + ": expected an array of shape (N, 3), got " +
                          std::to_string(a.ndim()) + " dimensions");
  }
  std::vector<Vec3> out(std::size_t(a.shape(0)));
  const double* p = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  return out;
}

PeriodicBox box(const std::vector<double>& lo, const std::vector<double>& hi, bool wrap) {
  if (lo.size() != 3 || hi.size() != 3) throw py::value_error("box: expected 3 numbers per corner");
  PeriodicBox b;
  b.min = Vec3(lo[0], lo[1], lo[2]);
  b.max = Vec3(hi[0], hi[1], hi[2]);
  b.wrap_x = b.wrap_z = wrap;
  return b;
}

py::dict fieldObservables(const Doubles& positions, const Doubles& velocities,
                          const std::vector<double>& lo, const std::vector<double>& hi, bool wrap,
                          double time, double link_distance, int min_subflock,
                          int correlation_min_birds) {
  const std::vector<Vec3> p = vectors(positions, "positions"),
                          v = vectors(velocities, "velocities");
  if (p.size() != v.size()) throw py::value_error("positions and velocities differ in length");
  FieldParams fp;
  fp.link_distance = link_distance;
  fp.min_subflock = min_subflock;
  fp.correlation_min_birds = correlation_min_birds;
  FieldObservables field;
  {
    py::gil_scoped_release release;
    field = measureField(p, v, box(lo, hi, wrap), fp);
  }
  const std::vector<double> values = observableValues(time, field);
  py::dict d;
  for (std::size_t c = 0; c < values.size(); ++c) d[observableColumns()[c].c_str()] = values[c];
  py::list correlations;
  for (const ClusterCorrelation& c : field.correlations) {
    py::dict e;
    e["cluster"] = c.cluster;
    e["birds"] = c.birds;
    e["r_m"] = py::array_t<double>(py::ssize_t(c.function.r.size()), c.function.r.data());
    e["velocity"] =
        py::array_t<double>(py::ssize_t(c.function.velocity.size()), c.function.velocity.data());
    e["speed"] = py::array_t<double>(py::ssize_t(c.function.speed.size()), c.function.speed.data());
    e["xi_velocity_m"] = c.function.xi_velocity;
    e["xi_speed_m"] = c.function.xi_speed;
    e["size_m"] = c.function.size;
    correlations.append(e);
  }
  d["correlations"] = correlations;
  return d;
}

py::dict flockMetrics(const Doubles& positions, const Doubles& velocities,
                      const std::vector<double>& lo, const std::vector<double>& hi, bool wrap,
                      double cluster_distance, int min_subflock, double close_distance,
                      double search_radius) {
  FlockSnapshot s;
  s.position = vectors(positions, "positions");
  s.velocity = vectors(velocities, "velocities");
  if (s.position.size() != s.velocity.size())
    throw py::value_error("positions and velocities differ in length");
  s.orientation.assign(s.position.size(), Quat::Identity());
  s.angular_velocity.assign(s.position.size(), Vec3::Zero());
  MetricsParams mp;
  mp.cluster_distance = cluster_distance;
  mp.min_subflock = min_subflock;
  mp.close_distance = close_distance;
  mp.search_radius = search_radius;
  FlockMeter meter(mp, box(lo, hi, wrap));
  const FlockMetrics m = meter.measure(s, {});
  py::dict d;
  d["mean_speed_mps"] = m.mean_speed;
  d["polarization"] = m.polarization;
  d["largest_cluster_fraction"] = m.largest_cluster_fraction;
  d["subflocks"] = m.subflocks;
  d["mean_nn_distance_m"] = m.mean_nn_distance;
  d["close_fraction"] = m.close_fraction;
  d["isolated_fraction"] = m.isolated_fraction;
  d["extent1_m"] = m.extent[0];
  d["extent2_m"] = m.extent[1];
  d["extent3_m"] = m.extent[2];
  d["extent_ratio_21"] = m.ratio21();
  d["extent_ratio_31"] = m.ratio31();
  d["mean_height_m"] = m.mean_height;
  d["min_height_m"] = m.min_height;
  d["max_height_m"] = m.max_height;
  return d;
}

py::dict spectrum(const Doubles& alpha, double dt, long first_step, int window, int hop,
                  double se_limit, double low_band, double high_lo, double high_hi,
                  bool keep_power) {
  if (alpha.ndim() != 2) throw py::value_error("alpha: expected an array of shape (steps, birds)");
  if (!(dt > 0)) throw py::value_error("dt: expected a step > 0 s");
  if (window < 8 || hop < 1) throw py::value_error("window >= 8 and hop >= 1 samples expected");
  const std::size_t steps = std::size_t(alpha.shape(0)), birds = std::size_t(alpha.shape(1));
  SpectrumParams sp;
  sp.window = window, sp.hop = hop, sp.se_limit = se_limit, sp.low_band = low_band;
  sp.high_lo = high_lo, sp.high_hi = high_hi;
  std::vector<double> power;
  std::vector<SpectrumFrame> frames;
  double bin_hz = 0;
  std::size_t bins = std::size_t(window) / 2 + 1;
  {
    py::gil_scoped_release release;
    FlockSpectrum fs(birds, 1.0 / dt, sp);
    const double* a = alpha.data();
    for (std::size_t t = 0; t < steps; ++t) {
      if (fs.add(std::span<const double>(a + t * birds, birds),
                 double(first_step + long(t)) * dt) &&
          keep_power) {
        const std::span<const double> p = fs.lastPower();
        power.insert(power.end(), p.begin(), p.end());
      }
    }
    frames = fs.frames();
    bin_hz = fs.binHz();
  }
  py::dict d;
  std::vector<double> time, se, low, high;
  for (const SpectrumFrame& f : frames)
    time.push_back(f.time), se.push_back(f.se), low.push_back(f.low), high.push_back(f.high);
  d["time"] = py::array_t<double>(py::ssize_t(time.size()), time.data());
  d["se"] = py::array_t<double>(py::ssize_t(se.size()), se.data());
  d["low"] = py::array_t<double>(py::ssize_t(low.size()), low.data());
  d["high"] = py::array_t<double>(py::ssize_t(high.size()), high.data());
  std::vector<double> freq(bins);
  for (std::size_t k = 0; k < bins; ++k) freq[k] = double(k) * bin_hz;
  d["frequency"] = py::array_t<double>(py::ssize_t(bins), freq.data());
  if (keep_power) {
    py::array_t<double> p({py::ssize_t(frames.size()), py::ssize_t(bins)});
    std::copy(power.begin(), power.end(), p.mutable_data());
    d["power"] = p;
  }
  return d;
}

py::dict spectralEvents(const Doubles& time, const Doubles& se, double start_time,
                        double threshold) {
  if (time.ndim() != 1 || se.ndim() != 1 || time.shape(0) != se.shape(0))
    throw py::value_error("time and se: expected two 1-D arrays of the same length");
  std::vector<SpectrumFrame> frames(std::size_t(time.shape(0)));
  for (std::size_t k = 0; k < frames.size(); ++k)
    frames[k].time = time.at(k), frames[k].se = se.at(k);
  const SpectralEvents ev = findSpectralEvents(frames, start_time, threshold);
  std::vector<double> t, s, dev;
  for (const SpectralEvent& e : ev.events)
    t.push_back(e.time), s.push_back(e.se), dev.push_back(e.deviation);
  py::dict d;
  d["time"] = py::array_t<double>(py::ssize_t(t.size()), t.data());
  d["se"] = py::array_t<double>(py::ssize_t(s.size()), s.data());
  d["deviation"] = py::array_t<double>(py::ssize_t(dev.size()), dev.data());
  d["slope"] = ev.slope;
  d["intercept"] = ev.intercept;
  return d;
}

}  // namespace

void bindAnalysis(py::module_& m) {
  m.def("field_observables", &fieldObservables);
  m.def("flock_metrics", &flockMetrics);
  m.def("spectrum", &spectrum);
  m.def("spectral_events", &spectralEvents);
  m.def("observable_columns", [] { return observableColumns(); });
  m.def("series_columns", [] { return seriesColumns(); });
}

}  // namespace flock2::python
