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
  const FlightModel model{appendixAFlightParams()};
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
  const FlightModel model{appendixAFlightParams()};
  const BodyState s = levelAt(10.0);
  const double yaw = 0.05;         // rad
  const double rate = yaw / 0.25;  // T / k_r = 0.2 rad/s
  const AttitudeTarget t = attitudeTarget(model, s, {yaw, 0.0}, Vec3::Zero(), kDt);
  EXPECT_FALSE(t.lift_limited);
  EXPECT_NEAR(t.bank, std::atan(10.0 * rate / 9.8), 1e-4);  // 11.5 degrees, right wing down
  EXPECT_NEAR(t.lift_accel.y(), 9.8, 1e-9);                 // weight still carried
  EXPECT_NEAR(t.lift_accel.z(), 10.0 * rate, 1e-4);         // centripetal v omega toward +z
  EXPECT_GT(t.angle_of_attack, 0.0);                        // more lift: nose up
}

TEST(AttitudeTarget, HardTurnIsLiftLimitedButKeepsTheWeight) {
  const FlightModel model{appendixAFlightParams()};
  const BodyState s = levelAt(10.0);
  const AttitudeTarget t = attitudeTarget(model, s, {1.5, 0.0}, Vec3::Zero(), kDt);
  EXPECT_TRUE(t.lift_limited);
  EXPECT_NEAR(t.lift_accel.y(), 9.8, 1e-9);
  EXPECT_NEAR(t.angle_of_attack,
              model.wing().angleForLift(0.9 * model.wing().maxLift() / std::cos(t.angle_of_attack)),
              2e-3);
  EXPECT_GT(t.bank, 55 * std::numbers::pi / 180);
  EXPECT_LT(t.bank, 70 * std::numbers::pi / 180);
}

TEST(AttitudeTarget, WithoutPitchDemandAClimbLevelsOut) {
  const FlightModel model{appendixAFlightParams()};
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
  const FlightModel model{appendixAFlightParams()};
  const BodyFrame f = BodyFrame::of(Quat::Identity());
  const Vec3 flow = Vec3(1, 0, 0.1).normalized();  // airflow 5.7 degrees to the right
  const Mat3 inertia = worldInertia(model, Quat::Identity());
  const Vec3 tau = stabilityTorque(model, f, inertia, flow, model.trimDynamicPressure());
  EXPECT_GT(tau.dot(f.forward.cross(flow)), 0.0);
  EXPECT_NEAR(tau.norm(), 0.7 * 400.0 * 2.8e-4 * std::atan(0.1), 1e-9);  // k_s omega_n^2 I theta
}

TEST(ControlTorque, DrivesTheBodyTowardTheTarget) {
  const FlightModel model{appendixAFlightParams()};
  const BodyState s = levelAt(10.0);
  AttitudeTarget t;
  t.orientation = Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX())) * s.orientation;  // roll right
  const Mat3 inertia = worldInertia(model, s.orientation);
  const Vec3 tau = controlTorque(model, s, t, inertia, Vec3::UnitX(), 0.0, kDt);
  // omega_n^2 I_roll theta = 400 * 1.5e-4 * 0.1 about +x.
  EXPECT_NEAR(tau.x(), 400.0 * 1.5e-4 * 0.1, 1e-9);
  EXPECT_NEAR(tau.y(), 0.0, 1e-12);
  EXPECT_NEAR(tau.z(), 0.0, 1e-12);
}

TEST(ControlTorque, TheImplicitServoActsOnTheErrorPredictedAtTheEndOfTheStep) {
  FlightParams p = appendixAFlightParams();  // omega_n = 20 rad/s, zeta 1
  p.attitude_servo = AttitudeServo::kImplicit;
  const FlightModel model(p);
  const BodyState s = levelAt(10.0);
  const Mat3 inertia = worldInertia(model, s.orientation);
  const double k = 400.0, c = 40.0, i_roll = 1.5e-4;
  // A roll error of 0.1 rad: k I theta / (1 + c dt + k dt^2).
  AttitudeTarget t;
  t.orientation = Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX())) * s.orientation;
  const double d = 1.0 + c * kDt + k * kDt * kDt;
  EXPECT_NEAR(controlTorque(model, s, t, inertia, Vec3::UnitX(), 0.0, kDt).x(),
              k * i_roll * 0.1 / d, 1e-12);
  // As dt -> 0 it is the explicit law's k I theta.
  EXPECT_NEAR(controlTorque(model, s, t, inertia, Vec3::UnitX(), 0.0, 1e-9).x(), k * i_roll * 0.1,
              1e-9);
  // A rate error alone, 1 rad/s of roll asked for: (k dt + c) I u / (1 + c dt + k dt^2).
  AttitudeTarget rate;
  rate.orientation = s.orientation;
  rate.angular_velocity = Vec3(1.0, 0, 0);
  EXPECT_NEAR(controlTorque(model, s, rate, inertia, Vec3::UnitX(), 0.0, kDt).x(),
              (k * kDt + c) * i_roll / d, 1e-12);
}

TEST(AttitudeTarget, TheTargetRateStaysBoundedAsTheAirspeedGoesToZero) {
  // A stalled bird (or one on the ground) at 1 cm/s: the rate a_perp / V would be ~1,000 rad/s.
  const FlightModel model{appendixAFlightParams()};
  for (const double speed : {0.01, 0.1, 0.5, 1.0}) {
    BodyState s = levelAt(speed);
    const AttitudeTarget t = attitudeTarget(model, s, {1.0, 0.5}, Vec3::Zero(), kDt);
    // At most (usable lift + g) / 1 m/s, whatever the airspeed below kMinTurnAirspeed.
    EXPECT_LT(t.angular_velocity.norm(), 2.0 * 9.8 / kMinTurnAirspeed) << speed << " m/s";
    EXPECT_TRUE(t.orientation.coeffs().allFinite());
  }
  // Above it the rate is the path's own, a_perp / V, as before: 9.8 / V for a bird whose lift
  // is too small to hold any weight at 2 m/s (about 0.04 of it).
  const AttitudeTarget t2 = attitudeTarget(model, levelAt(2.0), {}, Vec3::Zero(), kDt);
  EXPECT_GT(t2.angular_velocity.norm(), 0.9 * 9.8 / 2.0);
}

TEST(AttitudeTarget, AVerticalAirflowSeenBellyFirstStillGivesAnAttitude) {
  // Falling flat at 3 m/s with the belly down: the airflow (from below) runs along the body's
  // up axis, and so does world up. The lift asked for is tiny, so the lift direction comes from
  // the fallback, which must not be parallel to the flow.
  const FlightModel model{appendixAFlightParams()};
  BodyState s;
  s.velocity = Vec3(0, -3, 0);
  s.orientation = Quat::Identity();  // forward +x, up +y
  const AttitudeTarget t = attitudeTarget(model, s, {}, Vec3::Zero(), kDt);
  ASSERT_TRUE(t.orientation.coeffs().allFinite());
  EXPECT_NEAR(t.orientation.norm(), 1.0, 1e-9);
  const BodyFrame f = BodyFrame::of(t.orientation);
  EXPECT_NEAR(f.forward.cross(f.up).dot(f.side), 1.0, 1e-9);  // a right-handed frame
}

// The damped oscillator x'' = -w^2 x - 2 zeta w x' stepped as Bullet steps a body
// (semi-implicit Euler): |x| after n steps from x = 1, relative.
double oscillatorAfter(double w, double zeta, double dt, int steps) {
  double x = 1, v = 0;
  for (int i = 0; i < steps; ++i) {
    v += dt * (-w * w * x - 2 * zeta * w * v);
    x += dt * v;
  }
  return std::abs(x) + std::abs(v) / w;
}

TEST(AttitudeStepCheck, TheLimitIsWhereTheSteppedServoStartsToGrow) {
  FlightParams p = appendixAFlightParams();
  const FlightModel model(p);
  const AttitudeStepCheck c = attitudeStepCheck(model, kDt);
  // Appendix A's k_r 250 ms: omega_n = 20 rad/s, and with the weathercock torque at 18 m/s (k_s
  // 0.7, v_trim 10 m/s) the stiffest mode is 20 sqrt(1 + 0.7 * 1.8^2) = 36.2 rad/s.
  EXPECT_NEAR(c.omega, 20 * std::sqrt(1 + 0.7 * std::pow(18.0 / model.trimSpeed(), 2)), 1e-9);
  EXPECT_TRUE(c.stable());
  EXPECT_NEAR(c.omega_dt, c.omega * kDt, 1e-12);
  const double zeta = p.attitude_damping * 20 / c.omega;
  // Just inside the limit the stepped mode decays; just outside it grows.
  EXPECT_LT(oscillatorAfter(c.omega, zeta, 0.99 * c.max_dt, 4000), 1.0);
  EXPECT_GT(oscillatorAfter(c.omega, zeta, 1.01 * c.max_dt, 4000), 1.0);
  // max_bandwidth is the bandwidth whose mode sits on the limit at this dt.
  p.attitude_bandwidth = 0.999 * c.max_bandwidth;
  EXPECT_TRUE(attitudeStepCheck(FlightModel(p), kDt).stable());
  p.attitude_bandwidth = 1.001 * c.max_bandwidth;
  EXPECT_FALSE(attitudeStepCheck(FlightModel(p), kDt).stable());
}

// The same oscillator with the servo's part (w_s^2, 2 zeta w_s) acting on the state predicted
// at the end of the step and the weathercock part (w_w^2) on its start: |x| + |v| / w after n
// steps from x = 1.
double implicitOscillatorAfter(double w_s, double w_w, double zeta, double dt, int steps) {
  double x = 1, v = 0;
  const double k = w_s * w_s, c = 2 * zeta * w_s;
  for (int i = 0; i < steps; ++i) {
    const double a = -(k * (x + dt * v) + c * v) / (1 + c * dt + k * dt * dt) - w_w * w_w * x;
    v += dt * a;
    x += dt * v;
  }
  return std::abs(x) + std::abs(v) / std::sqrt(k + w_w * w_w);
}

TEST(AttitudeStepCheck, TheImplicitServoIsLimitedOnlyByTheWeathercockTorque) {
  FlightParams p = appendixAFlightParams();
  p.attitude_servo = AttitudeServo::kImplicit;
  const AttitudeStepCheck c = attitudeStepCheck(FlightModel(p), kDt);
  const double w_w = 20 * std::sqrt(0.7) * 18.0 / FlightModel(p).trimSpeed();  // at max_speed
  EXPECT_TRUE(c.stable());
  // Just inside the limit the stepped mode decays; just outside it grows.
  EXPECT_LT(implicitOscillatorAfter(20, w_w, 1.0, 0.99 * c.max_dt, 4000), 1.0);
  EXPECT_GT(implicitOscillatorAfter(20, w_w, 1.0, 1.01 * c.max_dt, 4000), 1.0);
  // Its limit is above the explicit servo's: a bandwidth the explicit one cannot step is stable.
  FlightParams e = appendixAFlightParams();
  const AttitudeStepCheck explicit_check = attitudeStepCheck(FlightModel(e), kDt);
  EXPECT_GT(c.max_bandwidth, 1.2 * explicit_check.max_bandwidth);
  p.attitude_bandwidth = e.attitude_bandwidth = 1.1 * explicit_check.max_bandwidth;
  EXPECT_FALSE(attitudeStepCheck(FlightModel(e), kDt).stable());
  EXPECT_TRUE(attitudeStepCheck(FlightModel(p), kDt).stable());
  // Without the weathercock torque nothing limits it.
  p.dynamic_stability = 0;
  p.attitude_bandwidth = 1e3;
  EXPECT_TRUE(attitudeStepCheck(FlightModel(p), kDt).stable());
  EXPECT_TRUE(std::isinf(attitudeStepCheck(FlightModel(p), kDt).max_bandwidth));
}

}  // namespace
}  // namespace flock2
