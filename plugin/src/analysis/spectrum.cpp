#include "flock2/analysis/spectrum.hpp"
#include "flock2/flight/body_state.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace flock2 {
namespace {

constexpr std::size_t kBlock = 128;  // birds per partial sum (fixed: thread-count independent)

std::mutex& plannerMutex() {  // FFTW's planner is not thread-safe; execution is
  static std::mutex m;
  return m;
}

}  // namespace

FlockSpectrum::FlockSpectrum(std::size_t birds, double sample_rate, const SpectrumParams& p,
                             int max_threads)
    : birds_(birds), sample_rate_(sample_rate), params_(p), max_threads_(std::max(1, max_threads)) {
  if (p.window < 8 || p.hop < 1 || !(sample_rate > 0)) {
    throw std::invalid_argument("spectrum: window >= 8, hop >= 1 and sample_rate > 0 required");
  }
  const int n = p.window;
  rings_.assign(birds * std::size_t(n), 0.0f);
  hann_.resize(std::size_t(n));
  for (int k = 0; k < n; ++k) hann_[k] = 0.5 * (1 - std::cos(2 * kPi * k / (n - 1)));
  const int bins = n / 2 + 1;
  for (int t = 0; t < max_threads_; ++t) {
    in_.push_back(fftw_alloc_real(std::size_t(n)));
    out_.push_back(fftw_alloc_complex(std::size_t(bins)));
  }
  {
    std::lock_guard lock(plannerMutex());
    plan_ = fftw_plan_dft_r2c_1d(n, in_[0], static_cast<fftw_complex*>(out_[0]), FFTW_ESTIMATE);
  }
  blocks_.assign(((birds + kBlock - 1) / kBlock) * std::size_t(bins), 0.0);
  total_.assign(std::size_t(bins), 0.0);
}

FlockSpectrum::~FlockSpectrum() {
  std::lock_guard lock(plannerMutex());
  fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  for (double* p : in_) fftw_free(p);
  for (void* p : out_) fftw_free(p);
}

bool FlockSpectrum::add(std::span<const double> samples, double time, int threads) {
  assert(samples.size() == birds_);
  const std::size_t n = std::size_t(params_.window);
  for (std::size_t b = 0; b < birds_; ++b) rings_[b * n + head_] = float(samples[b]);
  head_ = (head_ + 1) % n;  // now the oldest sample
  ++count_;
  time_ = time;
  if (count_ < long(n) || (count_ - long(n)) % params_.hop != 0) return false;
  transform(std::min(threads, max_threads_));
  return true;
}

void FlockSpectrum::transform(int threads) {
  const std::size_t n = std::size_t(params_.window), bins = n / 2 + 1;
  const std::int64_t blocks = std::int64_t(blocks_.size() / bins);
  const auto plan = static_cast<fftw_plan>(plan_);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t blk = 0; blk < blocks; ++blk) {
    const int t = omp_get_thread_num();
    double* in = in_[t];
    auto* out = static_cast<fftw_complex*>(out_[t]);
    double* sum = &blocks_[std::size_t(blk) * bins];
    std::fill(sum, sum + bins, 0.0);
    const std::size_t end = std::min(birds_, std::size_t(blk + 1) * kBlock);
    for (std::size_t b = std::size_t(blk) * kBlock; b < end; ++b) {
      const float* ring = &rings_[b * n];
      for (std::size_t k = 0; k < n; ++k) in[k] = ring[(head_ + k) % n] * hann_[k];  // oldest first
      fftw_execute_dft_r2c(plan, in, out);
      for (std::size_t f = 0; f < bins; ++f)
        sum[f] += out[f][0] * out[f][0] + out[f][1] * out[f][1];
    }
  }
  std::fill(total_.begin(), total_.end(), 0.0);
  for (std::int64_t blk = 0; blk < blocks; ++blk) {
    for (std::size_t f = 0; f < bins; ++f) total_[f] += blocks_[std::size_t(blk) * bins + f];
  }
  SpectrumFrame frame;
  frame.time = time_ - 0.5 * double(n - 1) / sample_rate_;
  const double hz = binHz();
  for (std::size_t f = 1; f < bins; ++f) {
    const double freq = f * hz;
    if (freq < params_.se_limit) frame.se += total_[f];
    if (freq < params_.low_band) frame.low += total_[f];
    if (freq >= params_.high_lo && freq < params_.high_hi) frame.high += total_[f];
  }
  frames_.push_back(frame);
}

SpectralEvents findSpectralEvents(const std::vector<SpectrumFrame>& frames, double start_time,
                                  double threshold) {
  std::vector<double> t, se;
  for (const SpectrumFrame& f : frames) {
    if (f.time >= start_time) t.push_back(f.time), se.push_back(f.se);
  }
  const std::size_t n = se.size();
  SpectralEvents result;
  if (n < 3) return result;
  std::vector<double> s(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t half = std::min<std::size_t>({2, j, n - 1 - j});  // symmetric at the ends
    const std::size_t lo = j - half, hi = j + half;
    double sum = 0;
    for (std::size_t k = lo; k <= hi; ++k) sum += se[k];
    s[j] = sum / double(hi - lo + 1);
  }
  double mt = 0, ms = 0;
  for (std::size_t j = 0; j < n; ++j) mt += t[j], ms += s[j];
  mt /= double(n), ms /= double(n);
  double cov = 0, var = 0;
  for (std::size_t j = 0; j < n; ++j)
    cov += (t[j] - mt) * (s[j] - ms), var += (t[j] - mt) * (t[j] - mt);
  const double slope = var > 0 ? cov / var : 0.0, intercept = ms - slope * mt;
  result.slope = slope;
  result.intercept = intercept;
  for (std::size_t j = 1; j + 1 < n; ++j) {
    if (!(s[j] > s[j - 1] && s[j] >= s[j + 1])) continue;
    const double trend = slope * t[j] + intercept;
    if (trend <= 0) continue;
    const double dev = (s[j] - trend) / trend;
    if (dev > threshold) result.events.push_back({t[j], s[j], dev});
  }
  return result;
}

void FlockSpectrum::saveState(StateWriter& out) const {
  out.section("SPEC");
  out.putVector(rings_);
  out.put(std::uint64_t(head_));
  out.put(std::int64_t(count_));
  out.put(time_);
  out.putVector(frames_);
}

void FlockSpectrum::loadState(StateReader& in) {
  in.section("SPEC");
  in.getVector(rings_, rings_.size());
  head_ = std::size_t(in.get<std::uint64_t>());
  count_ = long(in.get<std::int64_t>());
  in.get(time_);
  in.getVector(frames_);
  if (head_ >= std::size_t(params_.window)) {
    throw CheckpointError(in.what() + ": corrupt checkpoint: spectrum ring position " +
                          std::to_string(head_) + " of a " + std::to_string(params_.window) +
                          "-sample window");
  }
}

}  // namespace flock2
