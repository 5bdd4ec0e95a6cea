#include "flock2/analysis/kymograph.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "flock2/analysis/flock_shape.hpp"
#include "flock2/analysis/turn_propagation.hpp"

namespace flock2 {

namespace {

// Per bird, per sample: |angular acceleration| [rad/s^2] by central differences of omega.
std::vector<double> angularAcceleration(const FlockTracks& tracks) {
  const std::size_t T = tracks.samples(), n = tracks.birds;
  std::vector<double> out(T * n, 0.0);
  for (std::size_t t = 0; t < T; ++t) {
    const std::size_t a = t == 0 ? 0 : t - 1, b = t + 1 == T ? t : t + 1;
    const double span = tracks.time[b] - tracks.time[a];
    for (std::size_t i = 0; i < n; ++i) {
      out[t * n + i] =
          (tracks.angular_velocity[tracks.at(b, i)] - tracks.angular_velocity[tracks.at(a, i)])
              .norm() /
          span;
    }
  }
  return out;
}

// Series x at time t + lag, linear between samples of spacing `step` (NaN outside).
double shifted(const std::vector<double>& x, std::size_t stride, std::size_t offset,
               std::size_t samples, double at) {
  if (at < 0 || at > double(samples - 1)) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = std::min(samples - 2, std::size_t(at));
  const double f = at - double(k);
  return (1 - f) * x[k * stride + offset] + f * x[(k + 1) * stride + offset];
}

}  // namespace

Kymograph measureKymograph(const FlockTracks& tracks, const KymographParams& params) {
  const std::size_t T = tracks.samples(), n = tracks.birds;
  assert(T >= 3 && params.bins >= 2);
  Kymograph k;
  k.time = tracks.time;
  if (n == 0) return k;
  const std::size_t B = std::size_t(params.bins);

  // Bins along the long axis of the flock at the first sample.
  const std::span<const Vec3> first(tracks.position.data(), n);
  const FlockShape shape = measureShape(first, Vec3::UnitX());
  k.axis = shape.axis[2];
  std::vector<double> along(n);
  for (std::size_t i = 0; i < n; ++i) along[i] = (first[i] - shape.centroid).dot(k.axis);
  const auto [lo, hi] = std::minmax_element(along.begin(), along.end());
  k.bin_width = std::max(1e-9, (*hi - *lo) / double(B));
  std::vector<int> bin(n);
  k.birds.assign(B, 0);
  k.position.resize(B);
  for (std::size_t b = 0; b < B; ++b) k.position[b] = *lo + (double(b) + 0.5) * k.bin_width;
  for (std::size_t i = 0; i < n; ++i) {
    bin[i] = std::min(int(B) - 1, int((along[i] - *lo) / k.bin_width));
    ++k.birds[std::size_t(bin[i])];
  }

  // Bin means of the activity and the bank angle.
  const bool attitude = tracks.hasAttitude();
  const std::vector<double> signal =
      attitude ? angularAcceleration(tracks) : radialAcceleration(tracks);
  k.signal = attitude ? "angular_acceleration_radps2" : "radial_acceleration_mps2";
  k.activity.assign(T * B, 0.0);
  if (attitude) k.bank.assign(T * B, 0.0);
  for (std::size_t t = 0; t < T; ++t) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = std::size_t(bin[i]);
      k.activity[t * B + b] += signal[t * n + i] / k.birds[b];
      if (attitude) {
        k.bank[t * B + b] += bankAngleOf(BodyFrame::of(tracks.orientation[tracks.at(t, i)])) *
                             180.0 / kPi / k.birds[b];
      }
    }
  }

  // Standard units per usable bin, then the lag that best aligns neighbouring bins.
  std::vector<double> z(T * B, 0.0);
  std::vector<bool> usable(B, false);
  for (std::size_t b = 0; b < B; ++b) {
    if (k.birds[b] < params.min_birds) continue;
    double mean = 0, var = 0;
    for (std::size_t t = 0; t < T; ++t) mean += k.activity[t * B + b];
    mean /= double(T);
    for (std::size_t t = 0; t < T; ++t) var += std::pow(k.activity[t * B + b] - mean, 2);
    const double sd = std::sqrt(var / double(T));
    if (!(sd > 0)) continue;
    usable[b] = true;
    for (std::size_t t = 0; t < T; ++t) z[t * B + b] = (k.activity[t * B + b] - mean) / sd;
  }
  const double step = (tracks.time.back() - tracks.time.front()) / double(T - 1);
  // Lags up to max_lag, and no further than leaves half the samples overlapping.
  const long reach = std::min(long(std::ceil(params.max_lag / step * 10)), long(5 * (T - 1)));
  double best = -std::numeric_limits<double>::infinity();
  for (long s = -reach; s <= reach; ++s) {
    const double lag = double(s) / 10.0;  // in samples
    double sum = 0;
    long terms = 0;
    for (std::size_t b = 0; b + 1 < B; ++b) {
      if (!usable[b] || !usable[b + 1]) continue;
      for (std::size_t t = 0; t < T; ++t) {
        const double later = shifted(z, B, b + 1, T, double(t) + lag);
        if (std::isnan(later)) continue;
        sum += z[t * B + b] * later, ++terms;
      }
    }
    if (terms > 0 && sum / double(terms) > best) best = sum / double(terms), k.lag = lag * step;
  }
  k.alignment = std::isfinite(best) ? best : 0.0;
  k.wave_speed = k.lag != 0 ? k.bin_width / k.lag : std::numeric_limits<double>::infinity();
  return k;
}

}  // namespace flock2
