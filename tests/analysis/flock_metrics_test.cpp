#include "flock2/analysis/flock_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flock2 {
namespace {

FlockSnapshot lattice(int nx, int ny, int nz, double spacing, const Vec3& origin, const Vec3& v) {
  FlockSnapshot s;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        s.position.push_back(origin + spacing * Vec3(i, j, k));
        s.velocity.push_back(v);
        s.orientation.push_back(Quat::Identity());
        s.angular_velocity.push_back(Vec3::Zero());
      }
  return s;
}

PeriodicBox openBox() {
  PeriodicBox b;
  b.min = Vec3(-100, 0, -100);
  b.max = Vec3(100, 150, 100);
  return b;
}

TEST(FlockMetrics, ALatticeFlyingTogether) {
  FlockMeter meter({}, openBox());
  const FlockSnapshot s = lattice(10, 10, 10, 1.0, Vec3(0, 50, 0), Vec3(10, 0, 0));
  const FlockMetrics m = meter.measure(s, {});
  EXPECT_DOUBLE_EQ(m.mean_speed, 10.0);
  EXPECT_NEAR(m.polarization, 1.0, 1e-12);
  EXPECT_NEAR(m.mean_nn_distance, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.largest_cluster_fraction, 1.0);
  EXPECT_EQ(m.subflocks, 1);
  EXPECT_EQ(m.close_fraction, 0.0);
  // A cube of side 10 (points 0..9): variance 8.25 per axis, extents 2 sqrt(5 * 8.25) = 12.85.
  for (double e : m.extent) EXPECT_NEAR(e, 2 * std::sqrt(5 * 8.25), 1e-9);
  EXPECT_NEAR(m.ratio21(), 1.0, 1e-9);
}

TEST(FlockMetrics, TwoFlocksOpposedAreTwoSubflocksWithZeroPolarization) {
  FlockMeter meter({}, openBox());
  FlockSnapshot a = lattice(5, 5, 4, 1.0, Vec3(-50, 50, 0), Vec3(10, 0, 0));
  const FlockSnapshot b = lattice(5, 5, 4, 1.0, Vec3(50, 50, 0), Vec3(-10, 0, 0));
  for (std::size_t i = 0; i < b.size(); ++i) {
    a.position.push_back(b.position[i]);
    a.velocity.push_back(b.velocity[i]);
    a.orientation.push_back(b.orientation[i]);
    a.angular_velocity.push_back(b.angular_velocity[i]);
  }
  const FlockMetrics m = meter.measure(a, {});
  EXPECT_EQ(m.subflocks, 2);
  EXPECT_NEAR(m.polarization, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.largest_cluster_fraction, 0.5);
}

TEST(FlockMetrics, ALineIsElongatedAndSeamsDoNotSplitIt) {
  PeriodicBox box = openBox();
  box.wrap_x = box.wrap_z = true;
  FlockMeter meter({}, box);
  // 60 birds 1 m apart along x, straddling the x seam at +-100.
  FlockSnapshot s = lattice(60, 1, 1, 1.0, Vec3(70, 50, 0), Vec3(10, 0, 0));
  for (Vec3& p : s.position) p = box.wrapped(p);
  const FlockMetrics m = meter.measure(s, {});
  EXPECT_DOUBLE_EQ(m.largest_cluster_fraction, 1.0);
  EXPECT_NEAR(m.extent[0], 2 * std::sqrt(5 * (60.0 * 60 - 1) / 12), 1e-6);
  EXPECT_LT(m.ratio21(), 1e-6);
  EXPECT_NEAR(m.mean_nn_distance, 1.0, 1e-9);
}

TEST(FlockMetrics, CloseAndIsolatedBirds) {
  FlockMeter meter({}, openBox());
  FlockSnapshot s = lattice(2, 1, 1, 0.1, Vec3(0, 50, 0), Vec3(10, 0, 0));  // 0.1 m apart
  const FlockSnapshot far = lattice(1, 1, 1, 1.0, Vec3(60, 50, 0), Vec3(10, 0, 0));
  s.position.push_back(far.position[0]);
  s.velocity.push_back(far.velocity[0]);
  s.orientation.push_back(far.orientation[0]);
  s.angular_velocity.push_back(far.angular_velocity[0]);
  const std::uint8_t boundary[] = {0, 1, 1};
  const FlockMetrics m = meter.measure(s, boundary);
  EXPECT_NEAR(m.close_fraction, 2.0 / 3, 1e-12);
  EXPECT_NEAR(m.isolated_fraction, 1.0 / 3, 1e-12);
  EXPECT_NEAR(m.boundary_fraction, 2.0 / 3, 1e-12);
  EXPECT_EQ(m.subflocks, 0);  // no cluster of 10
}

}  // namespace
}  // namespace flock2
