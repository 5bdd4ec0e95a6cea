// ParallelDynamicsWorld against Bullet's own btDiscreteDynamicsWorld.
#include "flock2/bullet/parallel_world.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"

namespace flock2 {
namespace {

// 400 birds near the ground and a box they run into, so contacts, islands and the solver are
// exercised as well as free flight.
constexpr const char* kScene = R"(
[simulation]
duration = 10.0
settle_time = 0.0
[world]
min = [-40.0, 0.0, -40.0]
max = [40.0, 60.0, 40.0]
[[flock]]
count = 400
shape = "box"
center = [0.0, 6.0, 0.0]
size = [60.0, 8.0, 60.0]
heading_spread = 360.0
[[obstacle]]
shape = "box"
size = [20.0, 20.0, 20.0]
position = [0.0, 10.0, 0.0]
)";

// Every body's transform and velocities after `steps` steps of `world`, as raw bytes.
// `touching` counts the steps on which some body touched another.
template <typename World>
std::vector<unsigned char> flyAndRecord(World& world, const Scene& scene, int threads, int steps,
                                        int& touching) {
  auto inst = addSceneToWorld(world, scene, threads);
  touching = 0;
  for (int i = 0; i < steps; ++i) {
    world.stepSimulation(0.005f, 1, 0.005f);
    btDispatcher& d = *world.getDispatcher();
    bool any = false;
    for (int m = 0; m < d.getNumManifolds(); ++m) {
      any = any || d.getManifoldByIndexInternal(m)->getNumContacts() > 0;
    }
    touching += any;
  }
  std::vector<unsigned char> bytes;
  const auto append = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    bytes.insert(bytes.end(), c, c + n);
  };
  for (int i = 0; i < world.getNumCollisionObjects(); ++i) {
    const btRigidBody* b = btRigidBody::upcast(world.getCollisionObjectArray()[i]);
    if (b == nullptr) continue;
    append(&b->getWorldTransform(), sizeof(btTransform));
    append(&b->getLinearVelocity(), sizeof(btVector3));
    append(&b->getAngularVelocity(), sizeof(btVector3));
  }
  EXPECT_GT(inst->flock().size(), 0u);
  return bytes;
}

struct Parts {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
};

TEST(ParallelDynamicsWorld, BitIdenticalToBulletsOwnWorldOnOneAndTwoThreads) {
  const Scene scene = parseScene(kScene, "inline.toml");
  constexpr int kSteps = 300;
  Parts a;
  btDiscreteDynamicsWorld plain(&a.dispatcher, &a.broadphase, &a.solver, &a.config);
  int touching = 0;
  const auto reference = flyAndRecord(plain, scene, 1, kSteps, touching);
  for (int threads : {1, 2}) {
    Parts b;
    ParallelDynamicsWorld parallel(&b.dispatcher, &b.broadphase, &b.solver, &b.config, threads);
    int touching_here = 0;
    const auto bytes = flyAndRecord(parallel, scene, threads, kSteps, touching_here);
    EXPECT_EQ(touching_here, touching);
    ASSERT_EQ(bytes.size(), reference.size());
    EXPECT_EQ(0, std::memcmp(bytes.data(), reference.data(), bytes.size())) << threads;
  }
  EXPECT_GT(touching, 10);  // birds really touched the box or the ground on some steps
}

}  // namespace
}  // namespace flock2
