#pragma once
// The frequency analysis of paper section 3.2: a short-time Fourier transform of every bird's
// angular acceleration, power summed over birds (eqs. 30-33), and spectral events.

#include <cstddef>
#include <span>
#include <vector>

#include "flock2/io/state_stream.hpp"

namespace flock2 {

/// Settings of the STFT and its bands (paper section 3.2, Appendix A).
struct SpectrumParams {
  int window = 512;  ///< N, samples per transform (Appendix A: 512 bins)
  /// Samples between transforms. Ours: 8 (the author's plot column). A frame every 40 ms at
  /// dt 5 ms; 1 would transform every step at 8x the cost for the same spectra, finer in time.
  int hop = 8;
  double se_limit = 50.0;  ///< SE(t) sums bins with 0 < f < this [Hz] (eq. 33)
  double low_band = 25.0;  ///< low band: 0 < f < this [Hz] (Appendix B)
  double high_lo = 75.0;   ///< high band: high_lo <= f < high_hi [Hz] (Appendix B)
  double high_hi = 100.0;  ///< [Hz]
};

/// One transform of the flock: when, and the band sums of F_total(f, t).
struct SpectrumFrame {
  double time = 0;  ///< centre of the window [s]
  double se = 0;    ///< SE(t), eq. 33, bin 0 (the window's mean) excluded [(rad/s^2)^2]
  double low = 0;   ///< power in the low band
  double high = 0;  ///< power in the high band
};

/// Per-bird ring buffers of N samples and one FFTW real-to-complex plan, made once. Every `hop`
/// samples (once N are in) each bird's last N samples are Hann-windowed and transformed, and
/// |X(f)|^2 (eq. 31) is summed over birds (eq. 32) in fixed blocks of birds added in order, so
/// the result does not depend on the thread count.
class FlockSpectrum {
 public:
  FlockSpectrum(std::size_t birds, double sample_rate, const SpectrumParams& params,
                int max_threads = 1);
  ~FlockSpectrum();
  FlockSpectrum(const FlockSpectrum&) = delete;
  FlockSpectrum& operator=(const FlockSpectrum&) = delete;

  /// Adds one sample per bird (|alpha_i| [rad/s^2]) taken at `time` [s]. Returns true when it
  /// completed a frame (then lastPower() and frames().back() are the new frame).
  bool add(std::span<const double> samples, double time, int threads = 1);

  /// F_total(f) of the last frame, bins 0..N/2 [(rad/s^2)^2].
  std::span<const double> lastPower() const { return total_; }
  const std::vector<SpectrumFrame>& frames() const { return frames_; }
  /// Frequency of bin k is k * binHz() [Hz] (0.39 Hz at 200 Hz and N = 512).
  double binHz() const { return sample_rate_ / params_.window; }
  const SpectrumParams& params() const { return params_; }
  /// Checkpoints: every bird's ring buffer, where it starts, the samples and the time so far,
  /// and every frame made (the spectral events are found over all of them at the end).
  void saveState(StateWriter& out) const;
  /// See saveState(); throws CheckpointError for another bird count or window.
  void loadState(StateReader& in);

 private:
  void transform(int threads);

  std::size_t birds_;
  double sample_rate_;
  SpectrumParams params_;
  int max_threads_;
  std::vector<float> rings_;  // birds x N, oldest at `head_`
  std::size_t head_ = 0;
  long count_ = 0;
  double time_ = 0;
  std::vector<double> hann_;
  void* plan_ = nullptr;        // fftw_plan
  std::vector<double*> in_;     // per thread, fftw_malloc'd
  std::vector<void*> out_;      // per thread, fftw_complex*
  std::vector<double> blocks_;  // per block of birds: partial sums of |X|^2
  std::vector<double> total_;
  std::vector<SpectrumFrame> frames_;
};

/// A spectral event: a peak of SE(t) above its trend.
struct SpectralEvent {
  double time = 0;       ///< [s]
  double se = 0;         ///< SE at the peak (smoothed)
  double deviation = 0;  ///< (SE - trend) / trend at the peak
};

/// Spectral events and the trend line they were measured against.
struct SpectralEvents {
  std::vector<SpectralEvent> events;
  double slope = 0;      ///< trend of the smoothed SE [(rad/s^2)^2 / s]
  double intercept = 0;  ///< trend at t = 0
};

/// Finds events in `frames` from `start_time` on: SE is smoothed with a centred 5-frame moving
/// average (narrower, still centred, at the two ends); a straight trend line is fitted to it by
/// least squares; an event is a local maximum of the smoothed SE (greater than its left neighbour,
/// not less than its right) that lies more than `threshold` (0.01 for Fig. 8, 0.03 for Appendix B)
/// above the line, relative to the line. (The paper's "positive curvature" peaks; the author's
/// program used a 5-point shape test and an absolute threshold on a dB scale instead;
/// docs/design.md, "The author's program".)
SpectralEvents findSpectralEvents(const std::vector<SpectrumFrame>& frames, double start_time,
                                  double threshold);

}  // namespace flock2
