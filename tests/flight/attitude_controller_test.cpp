#include "flock2/flight/attitude_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flock2/flight/flight_step.hpp"

namespace flock2 {
namespace {

constexpr double kDt = 0.005;  // Appendix A time step [s]

BodyState levelAt(double speed) {
  BodyState s;
  s.velocity = Vec3(speed, 0, 0);
  s.orientation = levelOrientation(s.velocity);
  return s;
}

TEST(DemandRotation, DeflectsTheHeadingByDtOverReactionTime) {
  // Paper eqs. 17-19: F' = F rotated by (dt/k_r) T_psi about U and (dt/k_r) T_theta about S.
  const BodyFrame f = BodyFrame::of(Quat::Identity());
  const Quat q = demandRotation(f, {0.5, 0.0}, kDt, 0.25);
  const Vec3 fp = q * f.forward;
  EXPECT_NEAR(std::acos(fp.dot(f.forward)), 0.5 * kDt / 0.25, 1e-12);
  EXPECT_GT(fp.dot(f.side), 0.0);  // positive yaw turns right, toward S
  const Vec3 up = demandRotation(f, {0.0, 0.5}, kDt, 0.25) * f.forward;
  EXPECT_GT(up.dot(f.up), 0.0);  // positive pitch turns up, toward U
}

TEST(DemandFromRotation, RightTurnAboutTheVertical) {
  const BodyFrame f = BodyFrame::of(Quat::Identity());
  const TurnDemand d = demandFromRotation(f, Vec3(0, -0.3, 0));  // about -y: toward +z
  EXPECT_NEAR(d.yaw, 0.3, 1e-12);
  EXPECT_NEAR(d.pitch, 0.0, 1e-12);
}

TEST(AttitudeTarget, LevelTrimNeedsNoChange) {
  const FlightModel model{FlightParams{}};
  const BodyState s = levelAt(model.trimSpeed());
  const AttitudeTarget t = attitudeTarget(model, s, {}, Vec3::Zero(), kDt);
  EXPECT_FALSE(t.lift_limited);
  EXPECT_NEAR(t.angle_of_attack, 0.0, 1e-6);
  EXPECT_NEAR(t.bank, 0.0, 1e-12);
  EXPECT_NEAR(t.orientation.angularDistance(s.orientation), 0.0, 1e-6);
  EXPECT_NEAR((t.lift_accel - Vec3(0, 9.8, 0)).norm(), 0.0, 1e-12);
  const FlightOutput out = fly(model, s, {}, Vec3::Zero(), kDt);
  EXPECT_LT(out.torque.norm(), 1e-8);  // N m: a trimmed bird needs no torque
}

TEST(AttitudeTarget, CoordinatedTurnBanksByAtanOfVOmegaOverG) {
  const FlightModel model{FlightParams{}};
  const BodyState s = levelAt(10.0);
  const double yaw = 0.05;                    // rad
  const double rate = yaw / 0.25;             // T / k_r = 0.2 rad/s
  const AttitudeTarget t = attitudeTarget(model, s, {yaw, 0.0}, Vec3::Zero(), kDt);
  EXPECT_FALSE(t.lift_limited);
  EXPECT_NEAR(t.bank, std::atan(10.0 * rate / 9.8), 1e-4);  // 11.5 degrees, right wing down
  EXPECT_NEAR(t.lift_accel.y(), 9.8, 1e-9);                 // weight still carried
  EXPECT_NEAR(t.lift_accel.z(), 10.0 * rate, 1e-4);         // centripetal v omega toward +z
  EXPECT_GT(t.angle_of_attack, 0.0);                        // more lift: nose up
}

TEST(AttitudeTarget, HardTurnIsLiftLimitedButKeepsTheWeight) {
  const FlightModel model{FlightParams{}};
  const BodyState s = levelAt(10.0);
  const AttitudeTarget t = attitudeTarget(model, s, {1.5, 0.0}, Vec3::Zero(), kDt);
  EXPECT_TRUE(t.lift_limited);
  EXPECT_NEAR(t.lift_accel.y(), 9.8, 1e-9);
  EXPECT_NEAR(t.angle_of_attack, model.wing().angleForLift(0.9 * model.wing().maxLift() /
                                                          std::cos(t.angle_of_attack)),
              2e-3);
  EXPECT_GT(t.bank, 55 * std::numbers::pi / 180);
  EXPECT_LT(t.bank, 70 * std::numbers::pi / 180);
}

TEST(AttitudeTarget, WithoutPitchDemandAClimbLevelsOut) {
  const FlightModel model{FlightParams{}};
  BodyState s;
  const double gamma = 0.2;  // climbing 11.5 degrees
  s.velocity = 10.0 * Vec3(std::cos(gamma), std::sin(gamma), 0);
  s.orientation = levelOrientation(s.velocity);
  const AttitudeTarget t = attitudeTarget(model, s, {}, Vec3::Zero(), kDt);
  // Path pitch rate about +z (the side axis) is -level_gain * gamma / k_r.
  EXPECT_NEAR(t.path_rate.z(), -gamma / 0.25, 1e-9);
  EXPECT_LT(t.lift_accel.norm(), 9.8 * std::cos(gamma));  // less lift than weight support
}

TEST(StabilityTorque, SwingsTheBodyTowardTheAirflow) {
  const FlightModel model{FlightParams{}};
  const BodyFrame f = BodyFrame::of(Quat::Identity());
  const Vec3 flow = Vec3(1, 0, 0.1).normalized();  // airflow 5.7 degrees to the right
  const Mat3 inertia = worldInertia(model, Quat::Identity());
  const Vec3 tau = stabilityTorque(model, f, inertia, flow, model.trimDynamicPressure());
  EXPECT_GT(tau.dot(f.forward.cross(flow)), 0.0);
  EXPECT_NEAR(tau.norm(), 0.7 * 400.0 * 2.8e-4 * std::atan(0.1), 1e-9);  // k_s omega_n^2 I theta
}

TEST(ControlTorque, DrivesTheBodyTowardTheTarget) {
  const FlightModel model{FlightParams{}};
  const BodyState s = levelAt(10.0);
  AttitudeTarget t;
  t.orientation = Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX())) * s.orientation;  // roll right
  const Mat3 inertia = worldInertia(model, s.orientation);
  const Vec3 tau = controlTorque(model, s, t, inertia, Vec3::UnitX(), 0.0);
  // omega_n^2 I_roll theta = 400 * 1.5e-4 * 0.1 about +x.
  EXPECT_NEAR(tau.x(), 400.0 * 1.5e-4 * 0.1, 1e-9);
  EXPECT_NEAR(tau.y(), 0.0, 1e-12);
  EXPECT_NEAR(tau.z(), 0.0, 1e-12);
}

}  // namespace
}  // namespace flock2
