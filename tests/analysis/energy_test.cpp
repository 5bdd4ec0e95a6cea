// The energy analysis: level-flight powers, the residual formulas,
// flock means, the Reynolds speed floor, and the work-rate balance.
#include "flock2/analysis/energy.hpp"
#include "flock2/bullet/turn_demand_source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bullet/test_world.hpp"
#include "flock2/social/reynolds_perception.hpp"

namespace flock2 {
namespace {

constexpr double kDt = 0.005;

void step(testing::TestWorld& w) {
  w.world.stepSimulation(btScalar(kDt), 1, btScalar(kDt));
}

TEST(Energy, LevelFlightAtTenMetresPerSecond) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  step(w);
  const PowerTerms p = birdPowers(flock, 0, flock.snapshot().velocity[0], kDt);
  EXPECT_NEAR(p.lift, 7.84, 0.01 * 7.84);  // |L| v = m g v
  EXPECT_NEAR(p.drag, 2.37, 0.01 * 2.37);  // 1/2 rho v^3 A C_D = 2.375
  // F_res = thrust along the motion: P_accel = k_power^2 dt / m = 0.00352 W (the paper's
  // 0.0035), P_turn = 0 since thrust is along v (eq. 23).
  EXPECT_NEAR(p.accel, 0.2373 * 0.2373 * kDt / 0.08, 1e-6);
  EXPECT_NEAR(p.turn, 0.0, 1e-9);
  EXPECT_NEAR(p.mech, p.lift + p.drag + p.accel + p.turn, 1e-12);
  EXPECT_NEAR(p.thrust_work, 0.2373 * 10, 0.01);
  EXPECT_NEAR(p.induced_turn, 0.0, 1e-4);  // straight and level: no turning (W)
}

TEST(Energy, ResidualFormulasOfEquations26To29) {
  // Model force = lift + drag + gravity + (0.3 N forward, 0.4 N sideways): |F_res| = 0.5 N.
  const Vec3 lift(0, 0.784, 0), drag(-0.2, 0, 0), gravity(0, -0.784, 0);
  const Vec3 residual(0.3, 0, 0.4);
  const Vec3 v(10, 0, 0);
  const PowerTerms p =
      residualPowers(lift + drag + gravity + residual, lift, drag, gravity, v, 0.08, kDt);
  const double dv_along = 0.3 * kDt / 0.08, dv_side = 0.4 * kDt / 0.08;
  EXPECT_NEAR(p.accel, 0.5 * dv_along, 1e-12);
  EXPECT_NEAR(p.turn, 0.5 * dv_side, 1e-12);
  EXPECT_NEAR(p.lift, 7.84, 1e-12);
  EXPECT_NEAR(p.drag, 2.0, 1e-12);
}

TEST(Energy, InducedPowerOfATurn) {
  const FlightParams fp;
  // A level turn at 10 m/s with 9.8 m/s^2 centripetal: L = m g sqrt(2); the extra induced
  // power is 2 (L^2 - (m g)^2) / (rho v pi b^2).
  const double mg = 0.08 * 9.8;
  const double expected =
      2 * (2 * mg * mg - mg * mg) / (1.225 * 10 * std::numbers::pi * 0.38 * 0.38);
  EXPECT_NEAR(inducedTurnPower(fp, Vec3(0, 0, 9.8), Vec3(10, 0, 0)), expected, 1e-12);
}

TEST(Energy, FlockMeanIsTheMeanOfBirdMeans) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  HeadingHold hold;
  flock.setDemandSource(&hold);
  for (int i = 0; i < 3; ++i) flock.addBird({Vec3(0, 50, 10.0 * i), Vec3(8 + i, 0, 0)});
  hold.setTarget(1, 1.0);
  EnergyMeter meter(3);
  for (int s = 0; s < 200; ++s) {
    step(w);
    meter.add(flock, kDt);
  }
  const PowerTerms m = meter.flockMean();
  double lift = 0, turn = 0;
  for (int i = 0; i < 3; ++i)
    lift += meter.birdMean(i).lift / 3, turn += meter.birdMean(i).induced_turn / 3;
  EXPECT_NEAR(m.lift, lift, 1e-12);
  EXPECT_NEAR(m.induced_turn, turn, 1e-12);
  EXPECT_EQ(meter.samples(), 200);
  EXPECT_GT(meter.birdMean(1).induced_turn, 10 * std::abs(meter.birdMean(0).induced_turn));
}

TEST(Energy, WorkOfTheForcesIsTheChangeOfKineticAndPotentialEnergy) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  HeadingHold hold;
  flock.setDemandSource(&hold);
  flock.addBird({Vec3(0, 50, 0), Vec3(12, 0, 0)});
  hold.setTarget(0, 2.0);
  const double m = 0.08, g = 9.8;
  auto energy = [&] {
    const btVector3 v = flock.body(0).getLinearVelocity();
    return 0.5 * m * v.length2() + m * g * flock.body(0).getCenterOfMassPosition().y();
  };
  const double e0 = energy();
  double work = 0;  // of thrust, drag and lift (gravity is in the potential energy)
  for (int s = 0; s < 600; ++s) {
    step(w);
    const BirdTelemetry& t = flock.telemetry(0);
    const btVector3 bv = flock.body(0).getLinearVelocity();
    const Vec3 mid = 0.5 * (t.velocity + Vec3(bv.x(), bv.y(), bv.z()));  // semi-implicit Euler
    work += (t.flight.aero.thrust + t.flight.aero.drag + t.flight.aero.lift).dot(mid) * kDt;
  }
  const double de = energy() - e0;
  std::printf(
      "[measured] 3 s with a 115 deg turn: work of thrust+drag+lift %.5f J, "
      "change of kinetic+potential energy %.5f J\n",
      work, de);
  EXPECT_NEAR(work, de, 1e-4 * std::abs(de));  // 0.01 %, as the README says
}

TEST(Energy, ReynoldsSpeedFloorHolds) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  PeriodicBox box;
  ReynoldsParams rp;
  rp.align = 5.0;  // strong braking: neighbours fly the opposite way
  ReynoldsPerception reynolds(rp, 0.08, box, {0, 150}, 20, 20);
  flock.enableNeighbourSearch({});
  flock.setSteering(Steering::kForces);
  flock.setForceSource(&reynolds);
  flock.setForceMinSpeed(10.0);
  for (int i = 0; i < 20; ++i) {
    flock.addBird({Vec3(0, 60, i * 1.0), Vec3(i % 2 ? 10.0 : -10.0, 0.0, 0.1)});
  }
  double slowest = 1e9;
  for (int s = 0; s < 400; ++s) {
    step(w);
    for (std::size_t i = 0; i < flock.size(); ++i) {
      slowest = std::min(slowest, double(flock.body(i).getLinearVelocity().length()));
    }
  }
  EXPECT_GT(slowest, 10.0 - 1e-4);
  EXPECT_LT(slowest, 10.0 + 1e-3);  // the floor was reached, so it was tested
}

TEST(Energy, ReynoldsWorkIsSplitIntoTheSocialAndTheSpeedBandForce) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  PeriodicBox box;
  ReynoldsParams rp;
  rp.align = 5.0;  // neighbours flying the other way brake each other: the speed band pushes back
  ReynoldsPerception reynolds(rp, 0.08, box, {0, 150}, 20, 20);
  flock.enableNeighbourSearch({});
  flock.setSteering(Steering::kForces);
  flock.setForceSource(&reynolds);
  flock.setForceMinSpeed(10.0);
  for (int i = 0; i < 6; ++i) {
    flock.addBird({Vec3(0, 60, i * 1.0), Vec3(i % 2 ? 10.0 : -10.0, 0.0, 0.1)});
  }
  double social = 0, band = 0;
  for (int s = 0; s < 40; ++s) {
    step(w);
    for (std::size_t i = 0; i < flock.size(); ++i) {
      const BirdTelemetry& t = flock.telemetry(i);
      const PowerTerms p = birdPowers(flock, i, t.velocity, kDt);
      EXPECT_EQ(p.thrust_work, 0.0);  // no thrust in the baseline
      EXPECT_NEAR(p.social_work, t.social_force.dot(t.velocity), 1e-12);
      EXPECT_NEAR(p.speed_band_work, t.speed_force.dot(t.velocity), 1e-12);
      // Together they are the work of the whole model force.
      EXPECT_NEAR(p.social_work + p.speed_band_work, t.flight.force.dot(t.velocity), 1e-9);
      social += p.social_work, band += p.speed_band_work;
    }
  }
  EXPECT_LT(social, 0.0);  // alignment brakes
  EXPECT_GT(band, 0.0);    // and the speed band holds the floor against it
}

TEST(Energy, KinematicModeTurnsWithoutASideForce) {
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  HeadingHold hold;
  flock.setDemandSource(&hold);
  flock.setSteering(Steering::kKinematic);
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  hold.setTarget(0, std::numbers::pi / 2);
  double max_side_force = 0;
  for (int s = 0; s < 400; ++s) {
    step(w);
    const Vec3& v = flock.telemetry(0).velocity;
    const Vec3 f = flock.telemetry(0).flight.force;
    max_side_force = std::max(max_side_force, std::abs(f.dot(Vec3::UnitY().cross(v).normalized())));
  }
  const btVector3 v = flock.body(0).getLinearVelocity();
  EXPECT_NEAR(std::atan2(v.z(), v.x()), std::numbers::pi / 2, 0.02);  // it turned
  EXPECT_LT(max_side_force, 0.02);  // N: no horizontal force bent the path
}

}  // namespace
}  // namespace flock2
