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

// A kymograph series [t * bins + b] in standard units per bin; bins under min_birds, or
// constant, are not usable (and stay 0).
struct Standardised {
  std::vector<double> z;
  std::vector<bool> usable;
};
Standardised standardised(const std::vector<double>& series, const std::vector<int>& birds,
                          std::size_t T, const KymographParams& params) {
  const std::size_t B = birds.size();
  Standardised out{std::vector<double>(T * B, 0.0), std::vector<bool>(B, false)};
  for (std::size_t b = 0; b < B; ++b) {
    if (birds[b] < params.min_birds) continue;
    double mean = 0, var = 0;
    for (std::size_t t = 0; t < T; ++t) mean += series[t * B + b];
    mean /= double(T);
    for (std::size_t t = 0; t < T; ++t) var += std::pow(series[t * B + b] - mean, 2);
    const double sd = std::sqrt(var / double(T));
    if (!(sd > 0)) continue;
    out.usable[b] = true;
    for (std::size_t t = 0; t < T; ++t) out.z[t * B + b] = (series[t * B + b] - mean) / sd;
  }
  return out;
}

// The lag [s] maximising the mean over bin pairs (b, b + apart) and samples of
// z_b(t) z_{b+apart}(t + lag): the best whole-sample lag within max_lag (and leaving half the
// samples overlapping), refined by the vertex of the parabola through it and its neighbours.
struct BinLag {
  double lag = 0, alignment = 0;
  bool found = false;     ///< some pair of usable bins overlapped
  bool at_limit = false;  ///< the best lag is the search's limit: the peak may lie beyond it
};
BinLag bestLag(const Standardised& s, std::size_t T, double step, std::size_t apart,
               const KymographParams& params) {
  const std::size_t B = s.usable.size();
  assert(step > 0 && apart >= 1);
  const long reach =
      std::max(0L, std::min(long(std::floor(params.max_lag / step)), long((T - 1) / 2)));
  const auto product = [&](long lag) {
    double sum = 0;
    long terms = 0;
    for (std::size_t b = 0; b + apart < B; ++b) {
      if (!s.usable[b] || !s.usable[b + apart]) continue;
      for (std::size_t t = 0; t < T; ++t) {
        const long later = long(t) + lag;
        if (later < 0 || later >= long(T)) continue;
        sum += s.z[t * B + b] * s.z[std::size_t(later) * B + b + apart], ++terms;
      }
    }
    return terms > 0 ? sum / double(terms) : -std::numeric_limits<double>::infinity();
  };
  BinLag out;
  double best = -std::numeric_limits<double>::infinity();
  long at = 0;
  for (long lag = -reach; lag <= reach; ++lag) {
    const double p = product(lag);
    if (p > best) best = p, at = lag;
  }
  double shift = 0;
  if (std::isfinite(best) && at > -reach && at < reach) {
    const double a = product(at - 1), c = product(at + 1), curvature = a - 2 * best + c;
    if (curvature < 0) shift = 0.5 * (a - c) / curvature, best -= 0.25 * (a - c) * shift;
  }
  out.lag = (double(at) + shift) * step;
  out.alignment = std::isfinite(best) ? best : 0.0;
  out.found = std::isfinite(best);
  out.at_limit = out.found && reach > 0 && (at == -reach || at == reach);
  return out;
}

// bin_width / lag [m/s]; infinite for lag 0.
double waveSpeed(double bin_width, double lag) {
  return lag != 0 ? bin_width / lag : std::numeric_limits<double>::infinity();
}

}  // namespace

Kymograph measureKymograph(const FlockTracks& tracks, const KymographParams& params) {
  const std::size_t T = tracks.samples(), n = tracks.birds;
  assert(T >= 3 && params.bins >= 2);
  Kymograph k;
  k.time = tracks.time;
  if (n == 0) return k;
  const std::size_t B = std::size_t(params.bins);

  // Bins along the axis of the flock at the first sample.
  const std::span<const Vec3> first(tracks.position.data(), n);
  const FlockShape shape = measureShape(first, Vec3::UnitX());
  k.axis = shape.axis[2];
  if (params.axis == KymographAxis::kVelocity) {
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) mean += tracks.velocity[tracks.at(0, i)];
    if (mean.norm() > 0) k.axis = mean.normalized();
  }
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

  // The lag that best aligns neighbouring bins, for the activity and for the bank angle.
  const double step = (tracks.time.back() - tracks.time.front()) / double(T - 1);
  const BinLag activity = bestLag(standardised(k.activity, k.birds, T, params), T, step, 1, params);
  k.lag = activity.lag, k.alignment = activity.alignment;
  k.wave_speed = waveSpeed(k.bin_width, k.lag);
  if (attitude) {
    const Standardised bank = standardised(k.bank, k.birds, T, params);
    // How far the bank bands travel: bins 1 .. B/2 apart, and the speed through the origin of
    // separation against lag over the separations aligned without a break from 1 bin on. A
    // separation with no usable pair, or whose best lag is the search's limit, is NaN.
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double dl = 0, ll = 0;
    bool unbroken = true;
    for (std::size_t apart = 1; apart <= B / 2; ++apart) {
      const BinLag r = bestLag(bank, T, step, apart, params);
      if (apart == 1) {  // the neighbouring bins: the bank's own lag and wave speed
        k.bank_lag = r.lag, k.bank_alignment = r.alignment;
        k.bank_wave_speed = waveSpeed(k.bin_width, k.bank_lag);
      }
      const bool measured = r.found && !r.at_limit;
      const double separation = double(apart) * k.bin_width;
      k.bank_reach_lag.push_back(measured ? r.lag : kNaN);
      k.bank_reach_alignment.push_back(r.found ? r.alignment : kNaN);
      unbroken = unbroken && measured && r.alignment >= params.reach_alignment;
      if (unbroken) {
        dl += separation * r.lag, ll += r.lag * r.lag;
        k.bank_reach_distance = separation;
      }
    }
    if (k.bank_reach_distance > 0) {
      k.bank_reach_speed = ll > 0 ? dl / ll : std::numeric_limits<double>::infinity();
    }
  }
  return k;
}

}  // namespace flock2
