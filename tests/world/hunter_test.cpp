// Predators and prey in one world: escape and pursuit.
#include "flock2/world/hunter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bullet/test_world.hpp"
#include "flock2/bullet/demand_chain.hpp"
#include "flock2/bullet/flock.hpp"
#include "flock2/flight/flight_model.hpp"
#include "flock2/world/predator_escape.hpp"

namespace flock2 {
namespace {

constexpr double kDt = 0.005;  // Appendix A time step [s]

Vec3 position(const Flock& f, std::size_t i) {
  const btVector3 p = f.body(i).getCenterOfMassPosition();
  return {p.x(), p.y(), p.z()};
}
Vec3 velocity(const Flock& f, std::size_t i) {
  const btVector3 v = f.body(i).getLinearVelocity();
  return {v.x(), v.y(), v.z()};
}

TEST(FalconFlightParams, TrimAtFifteenMetresPerSecondWithThrustEqualToDrag) {
  const FlightModel falcon(falconFlightParams());
  EXPECT_NEAR(falcon.trimSpeed(), 15.0, 1e-9);
  const FlightParams& p = falcon.params();
  EXPECT_NEAR(p.thrust, 0.5 * p.air_density * 225.0 * p.wing_area * p.drag_coefficient_trim, 1e-12);
  EXPECT_NEAR(p.lift_coefficient_trim / p.drag_coefficient_trim, 8.0, 1e-12);
}

// A prey bird flying +x with a predator 10 m behind and 3 m to its left (-z) flying straight.
// Returns the prey's z velocity after 1.5 s and whether it reacted.
std::pair<double, bool> fleeFromBehind(double strength) {
  testing::TestWorld w;
  Flock prey(w.world, FlightParams{});
  Flock predators(w.world, falconFlightParams());
  PredatorEscapeParams params;
  params.strength = strength;
  PredatorEscape escape(&predators, params, PeriodicBox{});
  DemandChain chain(nullptr);
  chain.add(&escape);
  prey.setDemandSource(&chain);
  prey.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  predators.addBird({Vec3(-10, 50, -3), Vec3(15, 0, 0)});
  bool reacted = false;
  for (int i = 0; i < 300; ++i) {
    w.world.stepSimulation(btScalar(kDt), 1, btScalar(kDt));
    reacted = reacted || escape.reacting()[0];
  }
  return {velocity(prey, 0).z(), reacted};
}

TEST(PredatorEscape, ABirdWithAPredatorBehindItTurnsAway) {
  const auto [vz, reacted] = fleeFromBehind(1.0);
  const auto [vz_off, reacted_off] = fleeFromBehind(0.0);
  std::printf(
      "[measured] predator behind-left: prey v_z %.2f m/s after 1.5 s (%.4f with the "
      "term off)\n",
      vz, vz_off);
  EXPECT_TRUE(reacted);
  EXPECT_GT(vz, 2.0);              // turned right, away from the predator on its left
  EXPECT_NEAR(vz_off, 0.0, 1e-3);  // the same bird without the term flies straight on
}

TEST(PredatorEscape, BirdsFleeFromACallersOwnBody) {
  testing::TestWorld w;
  // The caller's "drone": a kinematic sphere of their own, 8 m behind and 3 m left of the bird.
  btSphereShape shape(0.3f);
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, &shape);
  info.m_startWorldTransform.setOrigin(btVector3(-8, 50, -3));
  btRigidBody drone(info);
  drone.setCollisionFlags(drone.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  w.world.addRigidBody(&drone);
  Flock prey(w.world, FlightParams{});
  PredatorEscape escape(nullptr, PredatorEscapeParams{}, PeriodicBox{});
  escape.addThreat(drone);
  DemandChain chain(nullptr);
  chain.add(&escape);
  prey.setDemandSource(&chain);
  prey.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  for (int i = 0; i < 300; ++i) w.world.stepSimulation(btScalar(kDt), 1, btScalar(kDt));
  EXPECT_GT(velocity(prey, 0).z(), 2.0);  // turned right, away from the drone on its left
  w.world.removeRigidBody(&drone);
}

TEST(Hunter, APredatorClosesOnALoneBirdAndCatchesIt) {
  testing::TestWorld w;
  Flock prey(w.world, FlightParams{});
  prey.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  Flock predators(w.world, falconFlightParams());
  HuntParams params;
  params.cruise_time = 0;  // attack at once
  Hunter hunter(prey, params, PeriodicBox{});
  predators.setDemandSource(&hunter);
  predators.addBird({Vec3(-40, 70, 30), Vec3(0, 0, -15)});  // 53 m away, crossing its path
  const double start = (position(prey, 0) - position(predators, 0)).norm();
  double closest = start, caught_at = -1;
  for (int i = 0; i < 6000 && caught_at < 0; ++i) {  // up to 30 s
    w.world.stepSimulation(btScalar(kDt), 1, btScalar(kDt));
    closest = std::min(closest, (position(prey, 0) - position(predators, 0)).norm());
    if (!hunter.catches().empty()) caught_at = hunter.catches()[0].time;
  }
  std::printf("[measured] lone bird: start %.1f m, closest %.2f m, caught at %.2f s, %ld strikes\n",
              start, closest, caught_at, hunter.strikes());
  EXPECT_LT(closest, params.catch_radius);
  ASSERT_EQ(hunter.catches().size(), 1u);
  EXPECT_EQ(hunter.catches()[0].bird, 0u);
  EXPECT_GT(caught_at, 0.0);
  EXPECT_EQ(hunter.state(0), HuntState::kRecover);
}

}  // namespace
}  // namespace flock2
