// A project of its own that links the installed flock2 package and flies one bird.
#include <btBulletDynamicsCommon.h>
#include <flock2/bullet/flock.hpp>
#include <flock2/version.hpp>

#include <cstdio>

int main() {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  flock2::Flock flock(world, flock2::FlightParams{});
  flock.addBird({});
  for (int i = 0; i < 200; ++i) world.stepSimulation(0.005f, 1, 0.005f);
  std::printf("consumer: %zu bird, flock2 %s, speed %.2f m/s\n", flock.size(), flock2::kVersion,
              flock.snapshot().velocity[0].norm());
  return flock.substeps() == 200 ? 0 : 1;
}
