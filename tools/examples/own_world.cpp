// Example: birds from a scene file in a Bullet world of your own.
//
// Builds a world with one body of its own (a tower the birds must fly around or over), loads a
// scene into it with flock2::addSceneToWorld, steps the world itself, and prints the flock
// metrics. Usage: own_world SCENE [SECONDS]
#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <cstdlib>
#include <flock2/analysis/flock_metrics.hpp>
#include <flock2/scene/scene_loader.hpp>
#include <flock2/scene/scene_world.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE [SECONDS]\n", argv[0]);
    return 2;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 2.0;

  // The caller's world, with gravity for the caller's own bodies.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, -9.8f, 0));

  // One body of our own: a static 4 x 60 x 4 m tower at the origin.
  btBoxShape tower_shape(btVector3(2, 30, 2));
  btRigidBody tower(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &tower_shape));
  tower.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 30, 0)));
  world.addRigidBody(&tower);

  flock2::Scene scene;
  try {
    scene = flock2::loadScene(argv[1]);
  } catch (const flock2::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  auto birds = flock2::addSceneToWorld(world, scene, /*threads=*/2);

  const double dt = scene.simulation.dt;
  const long steps = long(seconds / dt + 0.5);
  for (long i = 0; i < steps; ++i) world.stepSimulation(btScalar(dt), 1, btScalar(dt));

  flock2::FlockSnapshot state;
  birds->flock().readState(state);
  flock2::FlockMeter meter({}, scene.periodicBox());
  const flock2::FlockMetrics m = meter.measure(state, birds->boundaryActive());
  std::printf("own world: %zu birds + 1 tower + ground, %.2f s flown\n", birds->flock().size(),
              birds->flock().time());
  std::printf(
      "speed %.2f m/s, polarization %.3f, largest cluster %.3f, %d sub-flocks, "
      "nearest neighbour %.2f m, boundary birds %.3f, lowest bird %.2f m\n",
      m.mean_speed, m.polarization, m.largest_cluster_fraction, m.subflocks, m.mean_nn_distance,
      m.boundary_fraction, m.min_height);
  const bool ok = birds->flock().substeps() == steps;
  birds.reset();  // removes the birds and the ground before the world goes
  world.removeRigidBody(&tower);
  return ok ? 0 : 1;
}
