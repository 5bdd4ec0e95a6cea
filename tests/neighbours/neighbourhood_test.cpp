#include "flock2/neighbours/neighbourhood.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flock2 {
namespace {

TEST(IsVisible, RadiusAndFieldOfViewAreInclusive) {
  const Vec3 f = Vec3::UnitX();
  const double c = std::cos(0.5 * 290.0 * M_PI / 180);         // cos(145 deg)
  EXPECT_TRUE(isVisible(f, Vec3(10, 0, 0), 100.0, 100.0, c));  // exactly at R
  EXPECT_FALSE(isVisible(f, Vec3(10.001, 0, 0), 100.02, 100.0, c));
  EXPECT_FALSE(isVisible(f, Vec3(-5, 0, 0), 25.0, 100.0, c));    // dead behind: outside 290
  EXPECT_TRUE(isVisible(f, Vec3(0, 0, 5), 25.0, 100.0, c));      // to the side
  EXPECT_TRUE(isVisible(f, Vec3(-5, 0, 0), 25.0, 100.0, -1.0));  // fov 360 sees behind
  EXPECT_TRUE(isVisible(f, Vec3::Zero(), 0.0, 100.0, c));        // same point counts
}

TEST(InsertNearest, KeepsTheKNearestSortedWithTiesByIndex) {
  std::array<std::int32_t, kMaxNeighbours> list{};
  std::array<double, kMaxNeighbours> d2{};
  int count = 0;
  const double dist[] = {5, 1, 3, 1, 9, 0.5, 3};
  for (int j = 0; j < 7; ++j) insertNearest(list, d2, count, 4, j, dist[j]);
  ASSERT_EQ(count, 4);
  EXPECT_EQ(list[0], 5);
  EXPECT_EQ(list[1], 1);
  EXPECT_EQ(list[2], 3);
  EXPECT_EQ(list[3], 2);  // d2 3 at index 2 beats index 6
}

TEST(PeriodicBox, NearestImageAndWrap) {
  PeriodicBox box;
  box.min = Vec3(-30, 0, -30);
  box.max = Vec3(30, 100, 30);
  box.wrap_x = box.wrap_z = true;
  EXPECT_TRUE(box.displacement(Vec3(-25, 0, 0), Vec3(25, 0, 0)).isApprox(Vec3(-10, 0, 0)));
  EXPECT_TRUE(box.wrapped(Vec3(31, 5, -31)).isApprox(Vec3(-29, 5, 29)));
  EXPECT_EQ(box.wrapped(Vec3(30, 0, 0)).x(), -30);  // the max face is the min face
}

}  // namespace
}  // namespace flock2
