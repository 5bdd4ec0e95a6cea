// The flight model flown in Bullet: analytic checks of the physics.
#include "flock2/bullet/flock.hpp"
#include "flock2/bullet/turn_demand_source.hpp"
#include "flock2/flight/attitude_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "bullet/test_world.hpp"

namespace flock2 {
namespace {

constexpr double kDt = 0.005;  // Appendix A time step [s]
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

void step(testing::TestWorld& w) {
  w.world.stepSimulation(btScalar(kDt), 1, btScalar(kDt));
}

TEST(Flock, LevelFlightHoldsSpeedAndHeightForAMinute) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  double min_speed = 1e9, max_speed = 0, max_drift = 0;
  for (int i = 0; i < 12000; ++i) {  // 60 s
    step(w);
    const btVector3 bv = flock.body(0).getLinearVelocity();
    const Vec3 v(bv.x(), bv.y(), bv.z());
    min_speed = std::min(min_speed, v.norm());
    max_speed = std::max(max_speed, v.norm());
    max_drift = std::max(max_drift, std::abs(flock.body(0).getCenterOfMassPosition().y() - 50.0));
  }
  const AeroForces& a = flock.telemetry(0).flight.aero;
  std::printf(
      "[measured] level 60 s: speed %.4f..%.4f m/s, height drift %.4f m, "
      "P_lift %.3f W, P_drag %.3f W\n",
      min_speed, max_speed, max_drift, a.lift.norm() * a.airspeed, a.drag.norm() * a.airspeed);
  EXPECT_GT(min_speed, 9.9);
  EXPECT_LT(max_speed, 10.1);
  EXPECT_LT(max_drift, 1.0);
  EXPECT_NEAR(a.lift.norm() * a.airspeed, 7.84, 0.05);
  EXPECT_NEAR(a.drag.norm() * a.airspeed, 2.37, 0.02);
  EXPECT_EQ(flock.substeps(), 12000);
}

// Position of bird 0 at the start of every substep, indexed by substep number, flying a scripted
// sequence of heading changes at substeps that are multiples of 4, in calls of `substeps`.
std::vector<Vec3> flyScript(int substeps, int calls) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  HeadingHold hold;
  flock.setDemandSource(&hold);
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  std::vector<Vec3> track(std::size_t(substeps) * calls + 1, Vec3::Constant(NAN));
  for (int c = 0; c < calls; ++c) {
    const long n = flock.substeps();
    if (n == 1000) hold.setTarget(0, kPi / 2);   // at 5 s
    if (n == 4000) hold.setTarget(0, -kPi / 4);  // at 20 s
    if (n == 8000) hold.setTarget(0, kPi);       // at 40 s
    w.world.stepSimulation(btScalar(substeps * kDt), substeps + 1, btScalar(kDt));
    track[flock.substeps() - 1] = flock.snapshot().position[0];
  }
  EXPECT_EQ(flock.substeps(), long(substeps) * calls);
  return track;
}

TEST(Flock, OneOrFourSubstepsPerCallFlyTheSameTrajectory) {
  // 60 s as 12000 calls of one substep and as 3000 calls of four: forces are cleared and
  // re-applied every substep, so nothing piles up and the trajectories agree.
  const std::vector<Vec3> one = flyScript(1, 12000);
  const std::vector<Vec3> four = flyScript(4, 3000);
  double worst = 0, path = 0;
  int compared = 0;
  for (std::size_t n = 0; n + 1 < one.size(); ++n) {
    if (n > 0) path += (one[n] - one[n - 1]).norm();
    if (std::isnan(four[n].x())) continue;  // not the last substep of a call
    worst = std::max(worst, (four[n] - one[n]).norm());
    ++compared;
  }
  std::printf(
      "[measured] 1 vs 4 substeps over 60 s: max position difference %.3g m at %d "
      "samples, path %.1f m\n",
      worst, compared, path);
  EXPECT_GE(compared, 2900);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(path, 500.0);  // it really flew
}

TEST(Flock, NinetyDegreeTurnCompletesBankedWithMomentumFromForcesOnly) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  HeadingHold hold;
  flock.setDemandSource(&hold);
  const Vec3 v0(10, 0, 0);
  flock.addBird({Vec3(0, 50, 0), v0});
  hold.setTarget(0, kPi / 2);
  const double m = flock.model().params().mass;
  Vec3 impulse = Vec3::Zero();  // sum of applied force * dt [N s]
  double done = -1, max_bank = 0, min_height = 50, max_error = 0;
  for (int i = 0; i < 800; ++i) {  // 4 s
    step(w);
    impulse += flock.telemetry(0).flight.force * kDt;
    const btVector3 v = flock.body(0).getLinearVelocity();
    const double heading = std::atan2(v.z(), v.x());
    const double t = (i + 1) * kDt;
    if (done < 0 && std::abs(heading - kPi / 2) < 2.0 / kDeg) done = t;
    if (done >= 0) max_error = std::max(max_error, std::abs(heading - kPi / 2));
    max_bank = std::max(max_bank, bankAngleOf(BodyFrame::of(flock.snapshot().orientation[0])));
    min_height = std::min(min_height, double(flock.body(0).getCenterOfMassPosition().y()));
  }
  const btVector3 v = flock.body(0).getLinearVelocity();
  const Vec3 dp = m * (Vec3(v.x(), v.y(), v.z()) - v0);
  std::printf(
      "[measured] 90 deg turn: within 2 deg at %.3f s, max bank %.1f deg, height lost "
      "%.3f m, overshoot after %.2f deg, |m dv - sum F dt| = %.3g N s of |m dv| %.3g\n",
      done, max_bank * kDeg, 50 - min_height, max_error * kDeg, (dp - impulse).norm(), dp.norm());
  ASSERT_GT(done, 0);
  EXPECT_LT(done, 2.0);
  EXPECT_GT(max_bank, 20.0 / kDeg);  // a visible bank
  EXPECT_LT(50 - min_height, 3.0);
  EXPECT_LT(max_error, 2.0 / kDeg);  // stays on the new heading
  // No hidden velocity writes: the momentum change is the impulse of the applied forces.
  EXPECT_LT((dp - impulse).norm(), 1e-4 * dp.norm());
}

// The implicit servo (flight.attitude_servo) at a bandwidth the explicit one cannot step at
// dt 5 ms (its limit is 9.1 with the defaults; the scene loader refuses more): the 90 degree
// turn still completes, banked, without overshoot.
TEST(Flock, TheImplicitServoFliesANinetyDegreeTurnAtABandwidthTheExplicitOneCannotStep) {
  FlightParams p;
  p.attitude_servo = AttitudeServo::kImplicit;
  p.attitude_bandwidth = 12.0;
  ASSERT_TRUE(attitudeStepCheck(FlightModel(p), kDt).stable());
  FlightParams e = p;
  e.attitude_servo = AttitudeServo::kExplicit;
  ASSERT_FALSE(attitudeStepCheck(FlightModel(e), kDt).stable());
  testing::TestWorld w;
  Flock flock(w.world, p);
  HeadingHold hold;
  flock.setDemandSource(&hold);
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  hold.setTarget(0, kPi / 2);
  double done = -1, max_bank = 0, min_height = 50, max_error = 0;
  for (int i = 0; i < 800; ++i) {  // 4 s
    step(w);
    const btVector3 v = flock.body(0).getLinearVelocity();
    const double heading = std::atan2(v.z(), v.x());
    if (done < 0 && std::abs(heading - kPi / 2) < 2.0 / kDeg) done = (i + 1) * kDt;
    if (done >= 0) max_error = std::max(max_error, std::abs(heading - kPi / 2));
    max_bank = std::max(max_bank, bankAngleOf(BodyFrame::of(flock.snapshot().orientation[0])));
    min_height = std::min(min_height, double(flock.body(0).getCenterOfMassPosition().y()));
  }
  std::printf(
      "[measured] 90 deg turn, implicit servo at bandwidth 12: within 2 deg at %.3f s, max bank "
      "%.1f deg, height lost %.3f m, overshoot after %.2f deg\n",
      done, max_bank * kDeg, 50 - min_height, max_error * kDeg);
  ASSERT_GT(done, 0);
  EXPECT_LT(done, 2.0);
  EXPECT_GT(max_bank, 20.0 / kDeg);
  EXPECT_LT(50 - min_height, 3.0);
  EXPECT_LT(max_error, 2.0 / kDeg);
}

TEST(Flock, ASustainedLevelTurnBanksByAtanVOmegaOverGAndHoldsHeight) {
  // The heading target kept 0.07 rad ahead of the heading for 30 s: a demanded turn rate of
  // 0.07 / k_r = 1 rad/s, about what the default murmuration's birds turn at. A coordinated level
  // turn at speed V and rate w banks by atan(V w / g) and needs lift m g / cos(bank); the
  // controller must find it, so the bird neither sinks nor climbs.
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  HeadingHold hold;
  flock.setDemandSource(&hold);
  // Low, since Bullet's float positions lose climbs of a few mm/s higher up.
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  const double lead = 0.07;  // [rad]
  const double g = flock.model().params().gravity;
  double heading = 0, height_at_10s = 0;
  double sum_rate = 0, sum_speed = 0, sum_bank = 0, sum_climb = 0;
  int samples = 0;
  for (int i = 0; i < 6000; ++i) {  // 30 s
    hold.setTarget(0, heading + lead);
    step(w);
    const btVector3 v = flock.body(0).getLinearVelocity();
    const double now = std::atan2(v.z(), v.x());
    if (i >= 2000) {  // 10-30 s: past the roll-in
      sum_rate += wrapAngle(now - heading) / kDt;
      sum_speed += v.length();
      sum_bank += bankAngleOf(BodyFrame::of(flock.snapshot().orientation[0]));
      sum_climb += v.y();
      ++samples;
    } else {
      height_at_10s = flock.body(0).getCenterOfMassPosition().y();
    }
    heading = now;
  }
  const double rate = sum_rate / samples, speed = sum_speed / samples;
  const double bank = sum_bank / samples, climb = sum_climb / samples;
  const double height_change = flock.body(0).getCenterOfMassPosition().y() - height_at_10s;
  const double coordinated = std::atan(speed * rate / g);
  std::printf(
      "[measured] sustained turn 10-30 s: %.3f rad/s at %.3f m/s, bank %.2f deg (atan(V w / g) "
      "%.2f), vertical speed %.4f m/s, height change %.3f m\n",
      rate, speed, bank * kDeg, coordinated * kDeg, climb, height_change);
  EXPECT_NEAR(rate, lead / flock.model().params().reaction_time, 0.02);
  EXPECT_NEAR(bank, coordinated, 1.0 / kDeg);
  EXPECT_LT(std::abs(climb), 0.01);  // m/s; the murmuration's birds sink 0.23-0.37 m/s
  EXPECT_LT(std::abs(height_change), 0.2);
}

double speedAfterPitchDemand(double pitch, double seconds) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  testing::ConstantDemand demand({0.0, pitch});
  flock.setDemandSource(&demand);
  flock.addBird({Vec3(0, 100, 0), Vec3(10, 0, 0)});
  for (int i = 0; i < std::lround(seconds / kDt); ++i) step(w);
  return flock.body(0).getLinearVelocity().length();
}

TEST(Flock, DivingGainsSpeedAndClimbingLosesIt) {
  const double dive = speedAfterPitchDemand(-0.3, 2.0);
  const double climb = speedAfterPitchDemand(+0.3, 2.0);
  const double level = speedAfterPitchDemand(0.0, 2.0);
  std::printf("[measured] after 2 s: dive %.3f, level %.3f, climb %.3f m/s\n", dive, level, climb);
  EXPECT_GT(dive, level + 1.0);
  EXPECT_LT(climb, level - 1.0);
}

TEST(Flock, BirdsStayAwakeAndIgnoreEachOther) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  flock.addBird({Vec3(0, 50, 0.05), Vec3(10, 0, 0)});  // overlapping spheres
  const btRigidBody& b = flock.body(0);
  EXPECT_EQ(b.getActivationState(), DISABLE_DEACTIVATION);
  EXPECT_EQ(b.getBroadphaseHandle()->m_collisionFilterGroup, kBirdGroup);
  EXPECT_EQ(b.getBroadphaseHandle()->m_collisionFilterMask & kBirdGroup, 0);
  for (int i = 0; i < 100; ++i) step(w);
  EXPECT_EQ(w.dispatcher.getNumManifolds(), 0);
  EXPECT_NEAR(flock.body(0).getCenterOfMassPosition().z(), 0.0, 1e-4);  // no push apart
}

TEST(Flock, WorldGravityIsLeftToTheCallersBodies) {
  testing::TestWorld w;
  w.world.setGravity(btVector3(0, -10, 0));
  btSphereShape ball(0.5f);
  btRigidBody::btRigidBodyConstructionInfo info(1.0f, nullptr, &ball, btVector3(0.1f, 0.1f, 0.1f));
  btRigidBody rock(info);
  rock.setActivationState(DISABLE_DEACTIVATION);
  w.world.addRigidBody(&rock);
  Flock flock(w.world, FlightParams{});
  flock.addBird({Vec3(0, 50, 10), Vec3(10, 0, 0)});
  for (int i = 0; i < 200; ++i) step(w);                                 // 1 s
  EXPECT_NEAR(rock.getLinearVelocity().y(), -10.0, 1e-3);                // still falls
  EXPECT_NEAR(flock.body(0).getCenterOfMassPosition().y(), 50.0, 0.01);  // bird still flies
  w.world.removeRigidBody(&rock);
}

// A demand source that breaks one bird after a while.
class PoisonedDemand final : public TurnDemandSource {
 public:
  void computeDemands(const SubstepView& view, std::span<TurnDemand> d) override {
    for (TurnDemand& x : d) x = {};
    if (view.time > 0.5) d[2].yaw = std::numeric_limits<double>::quiet_NaN();
  }
};

TEST(Flock, NonFiniteValuesAreCaughtNamingBirdStepAndQuantity) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  PoisonedDemand poison;
  flock.setDemandSource(&poison);
  for (int i = 0; i < 4; ++i) flock.addBird({Vec3(0, 50, 5.0 * i), Vec3(10, 0, 0)});
  for (int i = 0; i < 200 && !flock.fault().set; ++i) step(w);
  ASSERT_TRUE(flock.fault().set);
  EXPECT_EQ(flock.fault().bird, 2u);
  EXPECT_STREQ(flock.fault().quantity, "torque");
  EXPECT_EQ(flock.fault().substep, 101);  // the first substep after t = 0.5 s
  EXPECT_EQ(flock.fault().message(), "non-finite torque of bird 2 at step 101 (t = 0.505 s)");
  EXPECT_TRUE(std::isfinite(flock.body(2).getLinearVelocity().x()));  // nothing bad was applied
}

TEST(Flock, RejectsAVerticalSpawnVelocity) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  EXPECT_THROW(flock.addBird({Vec3::Zero(), Vec3(0, 5, 0)}), std::invalid_argument);
  EXPECT_THROW(flock.addBird({Vec3::Zero(), Vec3::Zero()}), std::invalid_argument);
}

}  // namespace
}  // namespace flock2
