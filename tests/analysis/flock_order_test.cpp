#include "flock2/analysis/flock_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace flock2 {
namespace {

TEST(FlockOrder, AlignedVelocitiesArePolarized) {
  std::vector<Vec3> v;
  for (int i = 0; i < 100; ++i) v.push_back(Vec3(3, 0, 4) * (1.0 + 0.01 * i));
  const FlockOrder o = measureOrder(v);
  EXPECT_NEAR(o.polarization, 1.0, 1e-12);
  EXPECT_NEAR(o.mean_speed, 5.0 * 1.495, 1e-12);
  EXPECT_GT(o.speed_spread, 0.0);
}

TEST(FlockOrder, IsotropicVelocitiesGiveOneOverRootN) {
  // For N random directions |sum v^|^2 averages N, so N Phi^2 averages 1.
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = 1000, trials = 400;
  double mean = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<Vec3> v(n);
    for (Vec3& x : v) x = 10.0 * Vec3(g(rng), g(rng), g(rng)).normalized();
    const double phi = measureOrder(v).polarization;
    mean += n * phi * phi / trials;
  }
  EXPECT_NEAR(mean, 1.0, 0.15);
}

TEST(FlockOrder, ARotatingRingMillsAndATranslatingOneDoesNot) {
  // Birds on a horizontal ring of radius 20 m flying tangentially: a mill, polarization ~0.
  std::vector<Vec3> p, v_mill, v_line;
  const int n = 360;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.push_back(Vec3(50 + 20 * std::cos(a), 100, 20 * std::sin(a)));
    // Speeds differ from bird to bird: the milling is of unit vectors.
    v_mill.push_back((5.0 + i % 7) * Vec3(-std::sin(a), 0, std::cos(a)));
    v_line.push_back(Vec3(10, 0, 0));
  }
  const FlockOrder mill = measureOrder(v_mill, p);
  EXPECT_NEAR(mill.milling, 1.0, 1e-12);
  EXPECT_NEAR(mill.polarization, 0.0, 1e-12);
  // The same ring translating: r^ x v^ cancels around the ring.
  const FlockOrder line = measureOrder(v_line, p);
  EXPECT_NEAR(line.milling, 0.0, 1e-12);
  EXPECT_NEAR(line.polarization, 1.0, 1e-12);
  // Two birds at rest on the ring (either side, so the centroid stays at its centre) count in N
  // but add no direction: 360 / 362.
  std::vector<Vec3> p2 = p, v2 = v_mill;
  p2.push_back(Vec3(70, 100, 0)), v2.push_back(Vec3::Zero());
  p2.push_back(Vec3(30, 100, 0)), v2.push_back(Vec3::Zero());
  EXPECT_NEAR(measureOrder(v2, p2).milling, 360.0 / 362.0, 1e-12);
  // So does a bird exactly at the centroid: two birds circling it and one on it give 2 / 3.
  const std::vector<Vec3> p3 = {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)};
  const std::vector<Vec3> v3 = {Vec3(0, 0, -3), Vec3(0, 0, 3), Vec3(3, 0, 0)};
  EXPECT_NEAR(measureOrder(v3, p3).milling, 2.0 / 3.0, 1e-15);
  // Every other bird reversed: the two halves' turning cancels.
  for (int i = 0; i < n / 2; ++i) v_mill[std::size_t(2 * i)] = -v_mill[std::size_t(2 * i)];
  EXPECT_NEAR(measureOrder(v_mill, p).milling, 0.0, 1e-12);
  // Without positions there is no milling.
  EXPECT_EQ(measureOrder(v_line).milling, 0.0);
}

}  // namespace
}  // namespace flock2
