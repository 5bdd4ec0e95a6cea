#include "demo.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "flock2/bullet/flock.hpp"
#include "flock2/bullet/turn_demand_source.hpp"

namespace flock2::cli {
namespace {

constexpr double kDeg = 180.0 / kPi;

// One scripted heading change: at `time` [s], bird `bird` is given `heading` [rad].
struct ScriptedTurn {
  double time;
  std::size_t bird;
  double heading;
};

}  // namespace

int runDemo(const DemoOptions& o) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);

  Flock flock(world, FlightParams{});
  HeadingHold hold;
  flock.setDemandSource(&hold);
  for (int i = 0; i < 3; ++i) flock.addBird({Vec3(0.0, 50.0, 20.0 * i), Vec3(10.0, 0.0, 0.0)});
  const double pi = kPi;
  const ScriptedTurn script[] = {
      {2.0, 1, pi / 2},
      {6.0, 1, 0.0},
      {3.0, 2, pi},
      {8.0, 2, 0.0},
  };

  std::printf(
      "flock2 demo: 3 birds, dt %.3f s, %.1f s; bird 0 straight, bird 1 turns 90 deg "
      "right at 2 s and back at 6 s, bird 2 turns 180 deg at 3 s and back at 8 s\n",
      o.dt, o.duration);
  std::printf("%7s %4s %9s %9s %8s %9s %8s %8s %8s %8s\n", "t[s]", "bird", "speed", "height",
              "bank", "heading", "P_lift", "P_drag", "P_thrust", "alpha");
  std::printf("%7s %4s %9s %9s %8s %9s %8s %8s %8s %8s\n", "", "", "[m/s]", "[m]", "[deg]", "[deg]",
              "[W]", "[W]", "[W]", "[deg]");
  const long steps = std::lround(o.duration / o.dt);
  const long every = std::max(1L, std::lround(o.every / o.dt));
  for (long step = 0; step <= steps; ++step) {
    const double t = step * o.dt;
    for (const ScriptedTurn& s : script) {
      if (std::abs(s.time - t) < 0.5 * o.dt) hold.setTarget(s.bird, s.heading);
    }
    if (step > 0 && step % every == 0) {
      for (std::size_t i = 0; i < flock.size(); ++i) {
        const BirdTelemetry& tel = flock.telemetry(i);
        const BodyState st = flock.snapshot().state(i);
        const AeroForces& a = tel.flight.aero;
        std::printf(
            "%7.2f %4zu %9.3f %9.3f %8.2f %9.2f %8.3f %8.3f %8.3f %8.3f\n", t, i,
            st.velocity.norm(), st.position.y(), bankAngleOf(BodyFrame::of(st.orientation)) * kDeg,
            headingOf(st.velocity) * kDeg, a.lift.norm() * a.airspeed, a.drag.norm() * a.airspeed,
            a.thrust.norm() * a.airspeed, a.angle_of_attack * kDeg);
      }
    }
    if (step < steps) world.stepSimulation(btScalar(o.dt), 1, btScalar(o.dt));
  }
  return 0;
}

}  // namespace flock2::cli
