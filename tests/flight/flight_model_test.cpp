#include "flock2/flight/flight_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace flock2 {
namespace {

BodyState levelAt(double speed) {
  BodyState s;
  s.velocity = Vec3(speed, 0, 0);
  s.orientation = levelOrientation(s.velocity);
  return s;
}

TEST(FlightModel, TrimSpeedOfAppendixAIsTenMetresPerSecond) {
  const FlightModel model{FlightParams{}};
  // sqrt(2 m g / (rho A C_L)) = sqrt(2 * 0.784 / (1.225 * 0.0224 * 0.5714)) = 9.99987 m/s.
  EXPECT_NEAR(model.trimSpeed(), 10.0, 1e-3);
}

TEST(FlightModel, LevelFlightAtTrimBalancesWeightAndNearlyDrag) {
  const FlightModel model{FlightParams{}};
  const AeroForces f = aerodynamicForces(model, levelAt(10.0), Vec3::Zero());
  EXPECT_NEAR(f.angle_of_attack, 0.0, 1e-12);
  EXPECT_NEAR(f.lift.y(), 0.08 * 9.8, 1e-4);  // 0.784 N carries the weight
  EXPECT_NEAR(f.lift.x(), 0.0, 1e-12);        // perpendicular to the flow at trim
  EXPECT_NEAR(-f.drag.x(), 0.5 * 1.225 * 100 * 0.0224 * 0.1731, 1e-9);  // 0.23750 N
  EXPECT_NEAR(f.thrust.x(), 0.2373, 1e-12);                             // k_power along the motion
  EXPECT_NEAR(f.total().norm(), 0.0, 5e-4);  // net 0.0002 N: thrust 0.2373 vs drag
  // Powers of paper section 3.1: P_lift = |L| v = 7.84 W, P_drag = |D| v = 2.375 W.
  EXPECT_NEAR(f.lift.norm() * f.airspeed, 7.84, 0.01);
  EXPECT_NEAR(f.drag.norm() * f.airspeed, 2.375, 0.001);
}

TEST(FlightModel, WindIsAirflow) {
  const FlightModel model{FlightParams{}};
  BodyState s = levelAt(12.0);
  const AeroForces f = aerodynamicForces(model, s, Vec3(2.0, 0, 0));  // 2 m/s tailwind
  EXPECT_NEAR(f.airspeed, 10.0, 1e-12);
  EXPECT_NEAR(f.lift.y(), 0.784, 1e-3);
}

TEST(FlightModel, ThrustIsRaisedBelowAndCutAboveTheSpeedBand) {
  FlightParams p = appendixAFlightParams();
  EXPECT_DOUBLE_EQ(speedBandFactor(p, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(speedBandFactor(p, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(speedBandFactor(p, 4.0), 2.0);
  EXPECT_DOUBLE_EQ(speedBandFactor(p, 18.5), 0.5);
  EXPECT_DOUBLE_EQ(speedBandFactor(p, 30.0), 0.0);
  // The speed hold (on by default, off in the paper's law): + m (v_cruise - v) / (tau k_power),
  // floored at 0.
  p.cruise_hold_time = 1.0;
  EXPECT_DOUBLE_EQ(speedBandFactor(p, 10.0), 1.0);
  EXPECT_NEAR(speedBandFactor(p, 9.0), 1.0 + p.mass / p.thrust, 1e-12);
  EXPECT_NEAR(speedBandFactor(p, 11.0), 1.0 - p.mass / p.thrust, 1e-12);
  EXPECT_EQ(speedBandFactor(p, 17.9), 0.0);
}

TEST(FlightModel, LiftIsAlongTheBodyUpAxis) {
  const FlightModel model{FlightParams{}};
  BodyState s = levelAt(10.0);
  // Pitch the body 5 degrees nose up: lift follows the body up axis, tilted back.
  s.orientation = Quat(Eigen::AngleAxisd(5 * M_PI / 180, Vec3::UnitZ())) * s.orientation;
  const AeroForces f = aerodynamicForces(model, s, Vec3::Zero());
  EXPECT_NEAR(f.angle_of_attack, 5 * M_PI / 180, 1e-12);
  const Vec3 up = BodyFrame::of(s.orientation).up;
  EXPECT_NEAR(f.lift.normalized().dot(up), 1.0, 1e-12);
  EXPECT_GT(f.lift.norm(), 0.784 * 1.5);  // C_L(5 deg) = 0.5714 + 4.8 * 0.087 = 0.99
}

TEST(FlightModel, RejectsImpossibleParametersByName) {
  FlightParams p;
  p.min_speed = 20;  // above max_speed
  try {
    FlightModel model{p};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_speed"), std::string::npos);
  }
  p = FlightParams{};
  p.reaction_time = 0;
  EXPECT_THROW(FlightModel{p}, std::invalid_argument);
}

// Along the path in a level coordinated turn at bank phi: thrust minus drag minus the backward
// part of the body-up lift, L sin(alpha), with L cos(alpha) = m g / cos(phi) [N].
double levelTurnSurplus(const FlightModel& m, double speed, double bank) {
  const FlightParams& p = m.params();
  const double qa = 0.5 * p.air_density * speed * speed * p.wing_area;
  const double needed = p.mass * p.gravity / std::cos(bank);
  double lift = needed, alpha = 0;
  for (int k = 0; k < 50; ++k) {
    alpha = m.wing().angleForLift(lift / qa);
    lift = needed / std::cos(alpha);
  }
  return p.thrust - qa * m.wing().dragCoefficient(alpha) - lift * std::sin(alpha);
}

TEST(FlightModel, UnderConstantThrustASustainedBankCostsTheCruiseBranch) {
  // Lift along the body up axis tilts back by the angle of attack, an induced drag L sin(alpha)
  // that grows as the bird slows. Wings level, 10 m/s is a stable cruise (surplus > 0 below it,
  // < 0 above) and a second, unstable balance lies near 6.5 m/s; in a sustained 30 degree bank
  // the cruise moves below 9 m/s, and at 45 degrees the thrust cannot hold any speed between 5
  // and 12 m/s (docs/murmuration/readings.md, "Two speed branches").
  const FlightModel m{FlightParams{}};
  const double deg = std::numbers::pi / 180;
  EXPECT_NEAR(levelTurnSurplus(m, 10.0, 0.0), 0.0, 1e-3);
  EXPECT_GT(levelTurnSurplus(m, 9.0, 0.0), 0.01);
  EXPECT_LT(levelTurnSurplus(m, 11.0, 0.0), -0.01);
  EXPECT_GT(levelTurnSurplus(m, 7.0, 0.0), 0.0);
  EXPECT_LT(levelTurnSurplus(m, 6.2, 0.0), 0.0);
  EXPECT_LT(levelTurnSurplus(m, 9.5, 30 * deg), 0.0);
  EXPECT_GT(levelTurnSurplus(m, 8.6, 30 * deg), 0.0);
  for (double v = 5.0; v <= 12.0; v += 0.1) EXPECT_LT(levelTurnSurplus(m, v, 45 * deg), 0.0) << v;
}

}  // namespace
}  // namespace flock2
