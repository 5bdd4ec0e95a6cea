#include "flock2/flight/wing_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flock2 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(WingProfile, CalibratedToThePapersTrimCoefficients) {
  const WingProfile wing{FlightParams{}};
  EXPECT_NEAR(wing.liftCoefficient(0.0), 0.5714, 1e-12);  // section 3.1
  EXPECT_NEAR(wing.dragCoefficient(0.0), 0.1731, 1e-12);  // Appendix A
}

TEST(WingProfile, LiftingLineSlopeOfTheStarlingWing) {
  // AR = 0.38^2 / 0.0224 = 6.446; a = 2 pi / (1 + 2 / AR) = 4.796 per rad.
  const WingProfile wing{FlightParams{}};
  EXPECT_NEAR(wing.liftSlope(), 2 * std::numbers::pi / (1 + 2 / (0.38 * 0.38 / 0.0224)), 1e-12);
  const double numeric = (wing.liftCoefficient(1e-4) - wing.liftCoefficient(-1e-4)) / 2e-4;
  EXPECT_NEAR(numeric, wing.liftSlope(), 0.01);
}

TEST(WingProfile, LiftFallsAboveTheStallAngle) {
  const FlightParams p;
  const WingProfile wing{p};
  EXPECT_GT(wing.maxLift(), 1.2);
  EXPECT_LT(wing.maxLift(), 1.8);
  EXPECT_LT(wing.maxLiftAngle(), p.stall_angle);
  // Past the stall angle lift drops steeply and keeps dropping toward the flat-plate value.
  EXPECT_LT(wing.liftCoefficient(p.stall_angle), 0.8 * wing.maxLift());
  EXPECT_LT(wing.liftCoefficient(p.stall_angle + 5 * kDeg), wing.liftCoefficient(p.stall_angle));
  EXPECT_LT(wing.liftCoefficient(p.stall_angle + 5 * kDeg), 0.5 * wing.maxLift());
  // ... and separation drag rises.
  EXPECT_GT(wing.dragCoefficient(p.stall_angle + 5 * kDeg), 1.5 * wing.dragCoefficient(0.0));
  // Below the peak the curve rises monotonically.
  for (double a = wing.minLiftAngle(); a + 0.1 * kDeg <= wing.maxLiftAngle(); a += 0.1 * kDeg) {
    ASSERT_LT(wing.liftCoefficient(a), wing.liftCoefficient(a + 0.1 * kDeg)) << a;
  }
}

TEST(WingProfile, ASharpStallStaysFiniteAtEveryAngle) {
  // exp(k (alpha + alpha_s)) overflows above k ~ 200 at alpha = pi: the blend must not.
  for (const double sharpness : {30.0, 250.0, 1000.0, 1e5}) {
    FlightParams p;
    p.stall_sharpness = sharpness;
    const WingProfile wing(p);
    for (double a = -std::numbers::pi; a <= std::numbers::pi; a += 0.01) {
      ASSERT_TRUE(std::isfinite(wing.liftCoefficient(a))) << sharpness << " at " << a;
      ASSERT_TRUE(std::isfinite(wing.dragCoefficient(a))) << sharpness << " at " << a;
    }
    // Far past the stall the flat plate takes over: C_L(60 deg) = 2 sin^2 cos.
    const double a = 60 * kDeg;
    EXPECT_NEAR(wing.liftCoefficient(a), 2 * std::sin(a) * std::sin(a) * std::cos(a), 1e-6);
  }
}

TEST(WingProfile, AngleForLiftInvertsTheAttachedBranch) {
  const WingProfile wing{FlightParams{}};
  for (double cl : {-0.2, 0.0, 0.5714, 1.0, 1.3}) {
    EXPECT_NEAR(wing.liftCoefficient(wing.angleForLift(cl)), cl, 1e-5) << cl;
  }
  EXPECT_NEAR(wing.angleForLift(0.5714), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(wing.angleForLift(10.0), wing.maxLiftAngle());  // saturates, never stalls
}

TEST(WingProfile, RejectsImpossibleParameters) {
  FlightParams p;
  p.stall_angle = 0.0;
  EXPECT_THROW(WingProfile{p}, std::invalid_argument);
  p = FlightParams{};
  p.wing_area = -1;
  try {
    WingProfile wing{p};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wing_area"), std::string::npos);
  }
}

}  // namespace
}  // namespace flock2
