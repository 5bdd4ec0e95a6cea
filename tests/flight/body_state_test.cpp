#include "flock2/flight/body_state.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace flock2 {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);  // -pi maps to +pi: (-pi, pi]
  EXPECT_NEAR(wrapAngle(kPi + 0.1), -kPi + 0.1, 1e-12);
  // The author's fmod(., 180) bug would map 181 degrees to 1 degree; a real wrap gives -179.
  EXPECT_NEAR(wrapAngle(181.0 * kPi / 180), -179.0 * kPi / 180, 1e-12);
}

TEST(Heading, ZeroAlongXPositiveTowardZ) {
  EXPECT_DOUBLE_EQ(headingOf(Vec3(1, 0, 0)), 0.0);
  EXPECT_NEAR(headingOf(Vec3(0, 0, 1)), kPi / 2, 1e-12);
  EXPECT_NEAR(pathAngleOf(Vec3(1, 1, 0)), kPi / 4, 1e-12);
}

TEST(LevelOrientation, ForwardAlongDirectionWingsLevel) {
  const Quat q = levelOrientation(Vec3(3, 1, 4));
  const BodyFrame f = BodyFrame::of(q);
  EXPECT_NEAR((f.forward - Vec3(3, 1, 4).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(f.side.y(), 0.0, 1e-12);  // wings level
  EXPECT_NEAR(bankAngleOf(f), 0.0, 1e-12);
  EXPECT_NEAR((f.forward.cross(f.up) - f.side).norm(), 0.0, 1e-12);  // S = F x U
}

TEST(BankAngle, RightWingDownIsPositive) {
  // Roll 30 degrees about the forward axis (+x): the right wing (+z) goes down.
  const Quat q(Eigen::AngleAxisd(kPi / 6, Vec3::UnitX()));
  const BodyFrame f = BodyFrame::of(q);
  EXPECT_LT(f.side.y(), 0.0);
  EXPECT_NEAR(bankAngleOf(f), kPi / 6, 1e-12);
}

}  // namespace
}  // namespace flock2
