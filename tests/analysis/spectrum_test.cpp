// The STFT and the event detector against signals with known spectra.
#include "flock2/analysis/spectrum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace flock2 {
namespace {

constexpr double kRate = 200.0;  // Hz: dt = 5 ms (Appendix A)
constexpr double kPi = std::numbers::pi;

// Feeds `steps` samples of signal(bird, t) and returns the spectrum's last power.
template <class F>
std::vector<double> lastPower(FlockSpectrum& s, std::size_t birds, int steps, F signal) {
  std::vector<double> x(birds);
  for (int k = 0; k < steps; ++k) {
    for (std::size_t b = 0; b < birds; ++b) x[b] = signal(b, k / kRate);
    s.add(x, k / kRate, 2);
  }
  return {s.lastPower().begin(), s.lastPower().end()};
}

std::size_t argmax(const std::vector<double>& p, std::size_t from = 0) {
  return std::size_t(std::max_element(p.begin() + from, p.end()) - p.begin());
}

TEST(Spectrum, TenHertzSinePeaksAtItsBin) {
  FlockSpectrum s(1, kRate, {});
  const auto p =
      lastPower(s, 1, 600, [](std::size_t, double t) { return std::sin(2 * kPi * 10 * t); });
  EXPECT_NEAR(s.binHz(), 0.390625, 1e-12);                         // Appendix A: 0.39 Hz/bin
  EXPECT_EQ(argmax(p), std::size_t(std::lround(10 / s.binHz())));  // bin 26 (25.6)
}

TEST(Spectrum, OppositePhasesDoNotCancel) {
  FlockSpectrum one(1, kRate, {}), two(2, kRate, {});
  auto sine = [](std::size_t b, double t) { return std::sin(2 * kPi * 8 * t + (b ? kPi : 0.0)); };
  const auto p1 = lastPower(one, 1, 600, sine);
  const auto p2 = lastPower(two, 2, 600, sine);
  const std::size_t peak = argmax(p1);
  EXPECT_NEAR(p2[peak], 2 * p1[peak], 1e-9 * p1[peak]);  // power summed after the transform
}

TEST(Spectrum, ConstantSignalIsAllInBinZero) {
  FlockSpectrum s(3, kRate, {});
  const auto p = lastPower(s, 3, 512, [](std::size_t, double) { return 2.0; });
  EXPECT_EQ(argmax(p), 0u);
  double rest = 0;
  // The symmetric Hann window leaks into bin 1 (a quarter of bin 0's amplitude) and, being
  // not exactly periodic, a few 1e-7 further out.
  for (std::size_t f = 2; f < p.size(); ++f) rest += p[f];
  EXPECT_LT(rest, 1e-5 * p[0]);
  EXPECT_NEAR(s.frames().back().se, p[1], 1e-5 * p[1]);  // SE skips bin 0
}

TEST(Spectrum, WhiteNoiseIsFlat) {
  const std::size_t birds = 400;
  FlockSpectrum s(birds, kRate, {});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 1);
  const auto p = lastPower(s, birds, 512, [&](std::size_t, double) { return noise(rng); });
  // Mean over 400 birds: each bin is within 20 % of the average level (bins 2..255).
  double mean = 0;
  for (std::size_t f = 2; f < 256; ++f) mean += p[f] / 254;
  for (std::size_t f = 2; f < 256; ++f) EXPECT_NEAR(p[f], mean, 0.2 * mean) << f;
}

TEST(Spectrum, FramesEveryHopAndTheSameOnAnyThreadCount) {
  SpectrumParams params;
  FlockSpectrum a(300, kRate, params, 1), b(300, kRate, params, 2);
  std::vector<double> x(300);
  for (int k = 0; k < 700; ++k) {
    for (std::size_t i = 0; i < 300; ++i) x[i] = std::abs(std::sin(0.01 * k * (i + 1)));
    a.add(x, k / kRate, 1);
    b.add(x, k / kRate, 2);
  }
  ASSERT_EQ(a.frames().size(), std::size_t((700 - 512) / 8 + 1));
  for (std::size_t f = 0; f < a.lastPower().size(); ++f)
    EXPECT_EQ(a.lastPower()[f], b.lastPower()[f]);
}

TEST(SpectralEvents, FindsPlantedPeaksAndNoneInALine) {
  std::vector<SpectrumFrame> line, peaks;
  for (int j = 0; j < 400; ++j) {
    const double t = 0.04 * j;
    line.push_back({t, 100 + 2 * t, 0, 0});
    double se = 100 + 2 * t;
    for (double c : {3.0, 7.0, 12.0}) se += 20 * std::exp(-std::pow((t - c) / 0.2, 2));
    peaks.push_back({t, se, 0, 0});
  }
  EXPECT_TRUE(findSpectralEvents(line, 0, 0.01).events.empty());
  EXPECT_NEAR(findSpectralEvents(line, 0, 0.01).slope, 2.0, 1e-9);
  const auto e = findSpectralEvents(peaks, 0, 0.01).events;
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NEAR(e[0].time, 3.0, 0.05);
  EXPECT_NEAR(e[1].time, 7.0, 0.05);
  EXPECT_NEAR(e[2].time, 12.0, 0.05);
  EXPECT_TRUE(findSpectralEvents(peaks, 0, 0.5).events.empty());  // above every peak's deviation
}

}  // namespace
}  // namespace flock2
