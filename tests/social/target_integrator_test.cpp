#include "flock2/social/target_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace flock2 {
namespace {

const BodyFrame kLevelAlongX{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};

TEST(TargetIntegrator, AConstantDemandTheBodyCannotFollowDoesNotWindUp) {
  TargetIntegratorParams p;
  TargetState s;
  TurnDemand d;
  for (int k = 0; k < 10000; ++k)
    d = integrateTargets(s, kLevelAlongX, Vec3::UnitX(), {0.05, 0}, p, 0.005);
  EXPECT_NEAR(d.yaw, p.max_heading_error, 1e-12);  // held at the limit, not past it
  EXPECT_NEAR(s.heading, p.max_heading_error, 1e-12);
}

// A target 90 degrees ahead that gains 110 degrees more: the author's wrapped sum lands it at
// -160 degrees, on the other side (and the limit then holds it at -90 degrees); the saturating
// sum (social.saturating_target) keeps it at +90 degrees.
TEST(TargetIntegrator, TheSaturatingSumKeepsATargetAtItsLimitOnItsSide) {
  const double gain = 110.0 * std::numbers::pi / 180;
  for (const bool saturating : {false, true}) {
    TargetIntegratorParams p;
    p.saturating_sum = saturating;
    TargetState s;
    integrateTargets(s, kLevelAlongX, Vec3::UnitX(), {p.max_heading_error, 0}, p, p.target_step);
    ASSERT_NEAR(s.heading, p.max_heading_error, 1e-12);
    const TurnDemand d =
        integrateTargets(s, kLevelAlongX, Vec3::UnitX(), {gain, 0}, p, p.target_step);
    const double side = saturating ? 1.0 : -1.0;
    EXPECT_NEAR(d.yaw, side * p.max_heading_error, 1e-12) << "saturating " << saturating;
    EXPECT_NEAR(s.heading, side * p.max_heading_error, 1e-12) << "saturating " << saturating;
  }
}

TEST(TargetIntegrator, ThePitchTargetSettlesWhereDecayBalancesTheIncrement) {
  TargetIntegratorParams p;
  TargetState s;
  const double dt = 0.005, inc = 0.001;
  for (int k = 0; k < 4000; ++k) integrateTargets(s, kLevelAlongX, Vec3::UnitX(), {0, inc}, p, dt);
  EXPECT_NEAR(s.pitch, inc / (1 - std::exp(-dt / p.pitch_decay_time)), 1e-9);
  // And it is limited to the pitch range.
  for (int k = 0; k < 4000; ++k) integrateTargets(s, kLevelAlongX, Vec3::UnitX(), {0, 0.1}, p, dt);
  EXPECT_DOUBLE_EQ(s.pitch, p.pitch_max);
}

// A heading that turns at (demand / k_r), toward neighbours flying at 60 degrees, with the
// alignment increment k (psi_n - psi): the second-order loop settles on the neighbours'
// heading (`target`, 60 degrees unless given). Returns the heading after `seconds` and the largest
// overshoot [rad].
std::pair<double, double> alignLoop(double k, double k_r, double dt, double seconds,
                                    double heading_decay_time = 0,
                                    double target = std::numbers::pi / 3) {
  TargetIntegratorParams p;
  p.heading_decay_time = heading_decay_time;
  TargetState s;
  double psi = 0, overshoot = 0;
  for (long n = 0; n * dt < seconds; ++n) {
    const Vec3 motion(std::cos(psi), 0, std::sin(psi));
    const BodyFrame frame{motion, Vec3::UnitY(), motion.cross(Vec3::UnitY())};
    const TurnDemand d = integrateTargets(s, frame, motion, {k * (target - psi), 0}, p, dt);
    psi += d.yaw * dt / k_r;
    overshoot = std::max(overshoot, psi - target);
  }
  return {psi, overshoot};
}

TEST(TargetIntegrator, AnAlignmentLoopSettlesOnTheNeighboursHeadingAtAnyStep) {
  const auto [psi, overshoot] = alignLoop(0.6, 0.25, 0.005, 20.0);
  EXPECT_NEAR(psi, std::numbers::pi / 3, 1e-6);
  // The loop psi'' + psi'/k_r + k psi / (target_step k_r) = 0 is underdamped: zeta =
  // 1 / (2 sqrt(k k_r / target_step)) = 0.09 for k = 0.6, so it overshoots; the 90 degree
  // limit on the target's lead keeps the overshoot under the unlimited loop's
  // exp(-pi zeta / sqrt(1 - zeta^2)) = 75 % of the step.
  EXPECT_GT(overshoot, 0.1);
  EXPECT_LT(overshoot, 0.75 * std::numbers::pi / 3);
  const auto [psi_fine, overshoot_fine] = alignLoop(0.6, 0.25, 0.0025, 20.0);
  EXPECT_NEAR(psi_fine, psi, 1e-6);
  EXPECT_NEAR(overshoot_fine, overshoot, 0.05 * overshoot);  // the same loop at half the step
  std::printf(
      "[measured] integrating alignment loop (k 0.6, k_r 0.25 s): overshoot %.3f rad of "
      "%.3f at dt 5 ms, %.3f at 2.5 ms\n",
      overshoot, std::numbers::pi / 3, overshoot_fine);
}

TEST(TargetIntegrator, AHeadingLeakHoldsAConstantIncrementAtTheDocumentedLead) {
  TargetIntegratorParams p;
  p.heading_decay_time = 0.0975;
  TargetState s;
  const double dt = 0.005, inc = 0.001;
  TurnDemand d;
  for (int k = 0; k < 4000; ++k)
    d = integrateTargets(s, kLevelAlongX, Vec3::UnitX(), {inc, 0}, p, dt);
  const double lead = inc * (dt / p.target_step) / (1 - std::exp(-dt / p.heading_decay_time));
  EXPECT_NEAR(s.heading, lead, 1e-9);  // the bird flies along +x, heading 0
  EXPECT_NEAR(d.yaw, lead, 1e-9);
}

TEST(TargetIntegrator, AHeadingLeakDampsTheAlignmentLoopAsDocumented) {
  // A step small enough (2 degrees) that the target's lead stays far from max_heading_error, so
  // the loop is the linear one: x'' + (1/tau + 1/k_r) x' + k x / (target_step k_r) = 0, whose
  // overshoot from rest is exp(-pi zeta / sqrt(1 - zeta^2)).
  const double k = 0.6, k_r = 0.25, target_step = 0.005, tau = 0.0975, step = 2 * kPi / 180;
  const double omega = std::sqrt(k / (target_step * k_r));
  auto overshootOf = [](double zeta) {
    return std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta));
  };
  const double zeta = (1 / tau + 1 / k_r) / (2 * omega);  // 0.33
  const double zeta_no_leak = (1 / k_r) / (2 * omega);    // 0.09
  const auto [psi, overshoot] = alignLoop(k, k_r, 0.005, 20.0, tau, step);
  const auto [psi_no_leak, overshoot_no_leak] = alignLoop(k, k_r, 0.005, 20.0, 0, step);
  EXPECT_NEAR(psi, step, 1e-9);  // still settles on the neighbours' heading
  EXPECT_NEAR(overshoot / step, overshootOf(zeta), 0.1 * overshootOf(zeta));
  EXPECT_NEAR(overshoot_no_leak / step, overshootOf(zeta_no_leak), 0.1 * overshootOf(zeta_no_leak));
  std::printf(
      "[measured] alignment loop, 2 degree step: overshoot %.3f of the step with a %.4f s "
      "heading leak (linear theory, zeta %.2f: %.3f), %.3f without (zeta %.2f: %.3f)\n",
      overshoot / step, tau, zeta, overshootOf(zeta), overshoot_no_leak / step, zeta_no_leak,
      overshootOf(zeta_no_leak));
}

}  // namespace
}  // namespace flock2
