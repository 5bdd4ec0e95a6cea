// Each social term against a neighbour ahead, to the right, above, behind, and none at all.
#include "flock2/social/social_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flock2/neighbours/neighbourhood.hpp"

namespace flock2 {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;
const Quat kLevelEast = Quat::Identity();  // flying along +x, right is +z, up is +y

TEST(YawPitch, OfLocalDirections) {
  EXPECT_NEAR(yawPitchOf(Vec3(1, 0, 0)).yaw, 0.0, 1e-12);
  EXPECT_NEAR(yawPitchOf(Vec3(0, 0, 2)).yaw, kHalfPi, 1e-12);    // right
  EXPECT_NEAR(yawPitchOf(Vec3(0, 3, 0)).pitch, kHalfPi, 1e-12);  // up
  EXPECT_NEAR(yawPitchOf(Vec3(-1, 0, 0)).yaw, std::numbers::pi, 1e-12);
  EXPECT_EQ(yawPitchOf(Vec3::Zero()).yaw, 0.0);
}

TEST(Avoidance, TurnsAwayScaledByOneOverDistance) {
  // Ahead: the direction is straight on, so neither yaw nor pitch moves.
  const TurnDemand ahead = avoidanceTerm(kLevelEast, Vec3(2, 0, 0), 0.02, 0.2);
  EXPECT_NEAR(ahead.yaw, 0.0, 1e-12);
  EXPECT_NEAR(ahead.pitch, 0.0, 1e-12);
  // Right at 2 m: turn left by k/d * 90 degrees.
  const TurnDemand right = avoidanceTerm(kLevelEast, Vec3(0, 0, 2), 0.02, 0.2);
  EXPECT_NEAR(right.yaw, -0.02 / 2 * kHalfPi, 1e-12);
  // Above at 0.1 m (under the floor): pitch down at the floor's strength.
  const TurnDemand above = avoidanceTerm(kLevelEast, Vec3(0, 0.1, 0), 0.02, 0.2);
  EXPECT_NEAR(above.pitch, -0.02 / 0.2 * kHalfPi, 1e-12);
}

TEST(Avoidance, TheInverseSquareFalloffEqualsTheInverseAtOneMetre) {
  constexpr auto kSquare = AvoidFalloff::kInverseSquare;
  // At 1 m both laws give k_avoid times the 90-degree bearing.
  EXPECT_NEAR(avoidanceTerm(kLevelEast, Vec3(0, 0, 1), 0.02, 1.0, kSquare).yaw,
              avoidanceTerm(kLevelEast, Vec3(0, 0, 1), 0.02, 1.0).yaw, 1e-15);
  // At 2.5 m the square law is 1/6.25, the paper's 1/2.5.
  EXPECT_NEAR(avoidanceTerm(kLevelEast, Vec3(0, 0, 2.5), 0.02, 1.0, kSquare).yaw,
              -0.02 / 6.25 * kHalfPi, 1e-15);
  // Under the author's 1 m floor a bird 0.5 m away counts as 1 m away.
  EXPECT_NEAR(avoidanceTerm(kLevelEast, Vec3(0, 0.5, 0), 0.02, 1.0, kSquare).pitch, -0.02 * kHalfPi,
              1e-15);
}

TEST(Alignment, TurnsTowardTheNeighboursHeading) {
  EXPECT_NEAR(alignmentTerm(kLevelEast, Vec3(10, 0, 0), 0.6).yaw, 0.0, 1e-12);
  EXPECT_NEAR(alignmentTerm(kLevelEast, Vec3(10, 0, 10), 0.6).yaw, 0.6 * kHalfPi / 2, 1e-12);
  EXPECT_NEAR(alignmentTerm(kLevelEast, Vec3(10, 10, 0), 0.6).pitch, 0.6 * kHalfPi / 2, 1e-12);
}

TEST(Cohesion, TurnsTowardTheNeighboursCentroid) {
  EXPECT_NEAR(cohesionTerm(kLevelEast, Vec3(0, 0, 5), 0.004).yaw, 0.004 * kHalfPi, 1e-12);
  EXPECT_NEAR(cohesionTerm(kLevelEast, Vec3(0, 5, 0), 0.004).pitch, 0.004 * kHalfPi, 1e-12);
}

TEST(Boundary, FullWithNoNeighboursFadingToZeroAtB) {
  EXPECT_DOUBLE_EQ(boundaryWeight(0, 20, 0.1), 0.1);  // none at all: full strength
  EXPECT_DOUBLE_EQ(boundaryWeight(10, 20, 0.1), 0.05);
  EXPECT_DOUBLE_EQ(boundaryWeight(20, 20, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(boundaryWeight(25, 20, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(boundaryWeight(0, 0, 0.1), 0.0);  // B = 0: off
  // The centroid is behind: the demand is the full half-turn, scaled.
  const TurnDemand back = boundaryTerm(kLevelEast, Vec3(-50, 0, 1e-9), 0, 20, 0.1);
  EXPECT_NEAR(std::abs(back.yaw), 0.1 * std::numbers::pi, 1e-6);
}

TEST(Behind, OutsideTheFieldOfViewIsNotANeighbour) {
  const double c = std::cos(0.5 * 290 * std::numbers::pi / 180);
  EXPECT_FALSE(isVisible(Vec3::UnitX(), Vec3(-3, 0, 0.5), 9.25, 100, c));
}

TEST(Altitude, PitchesUpNearTheGroundAndDownUnderTheCeiling) {
  const BodyFrame f = BodyFrame::of(kLevelEast);
  const TurnDemand low = altitudeTerm(f, Vec3::UnitX(), 5.0, 100.0, 20, 0.5, 20, 0.5);
  EXPECT_NEAR(low.pitch, 0.5 * 0.75, 1e-12);
  EXPECT_NEAR(low.yaw, 0.0, 1e-12);
  const TurnDemand high = altitudeTerm(f, Vec3::UnitX(), 100.0, 10.0, 20, 0.5, 20, 0.5);
  EXPECT_NEAR(high.pitch, -0.25, 1e-12);
  const TurnDemand mid = altitudeTerm(f, Vec3::UnitX(), 50.0, 50.0, 20, 0.5, 20, 0.5);
  EXPECT_EQ(mid.pitch, 0.0);
}

TEST(OnSphere, YawWrapsPitchIsHeld) {
  const TurnDemand t = onSphere({3.0 + 1.0, 2.0});
  EXPECT_NEAR(t.yaw, 4.0 - 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(t.pitch, kHalfPi, 1e-12);
  // Unwrapped (the turn commit's increments): the yaw stays, the pitch is still held.
  const TurnDemand u = onSphere({4.0, -2.0}, false);
  EXPECT_EQ(u.yaw, 4.0);
  EXPECT_NEAR(u.pitch, -kHalfPi, 1e-12);
}

}  // namespace
}  // namespace flock2
