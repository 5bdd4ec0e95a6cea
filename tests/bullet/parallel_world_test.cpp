// ParallelDynamicsWorld against Bullet's own btDiscreteDynamicsWorld.
#include "flock2/bullet/parallel_world.hpp"

#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <gtest/gtest.h>

#include <functional>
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
// Two plain boxes of 1 m (not birds), one resting on the ground at x = z = 35 m and one dropped
// onto it from 3 m: free fall, a two-body island, then sleep.
struct Boxes {
  btBoxShape shape{btVector3(0.5f, 0.5f, 0.5f)};
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  void addTo(btDiscreteDynamicsWorld& world) {
    for (float y : {0.5f, 4.0f}) {
      btVector3 inertia;
      shape.calculateLocalInertia(2.0f, inertia);
      btRigidBody::btRigidBodyConstructionInfo info(2.0f, nullptr, &shape, inertia);
      info.m_startWorldTransform.setOrigin(btVector3(35.0f, y, 35.0f));
      bodies.push_back(std::make_unique<btRigidBody>(info));
      world.addRigidBody(bodies.back().get());
    }
  }
  void removeFrom(btDiscreteDynamicsWorld& world) {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }
};

template <typename World>
std::vector<unsigned char> flyAndRecord(World& world, const Scene& scene, int threads, int steps,
                                        int& touching, Boxes* boxes = nullptr) {
  auto inst = addSceneToWorld(world, scene, threads);
  if (boxes != nullptr) boxes->addTo(world);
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
  if (boxes != nullptr) boxes->removeFrom(world);
  return bytes;
}

struct Parts {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
};

// Flies `scene` (with the two boxes if `with_boxes`) for `steps` steps in Bullet's own world
// and in a ParallelDynamicsWorld on `threads` threads, expects the same bytes and the same
// touching count, and returns the parallel world's solver path counts. `touching` is the
// reference's count of steps on which some body touched another.
SolverPathCounts compareWithBullet(
    const Scene& scene, int threads, int steps, bool with_boxes, int& touching,
    const std::function<void(btDiscreteDynamicsWorld&)>& configure = nullptr) {
  Parts a, b;
  Boxes boxes_a, boxes_b;
  btDiscreteDynamicsWorld plain(&a.dispatcher, &a.broadphase, &a.solver, &a.config);
  if (configure) configure(plain);
  const auto reference =
      flyAndRecord(plain, scene, 1, steps, touching, with_boxes ? &boxes_a : nullptr);
  ParallelDynamicsWorld parallel(&b.dispatcher, &b.broadphase, &b.solver, &b.config, threads);
  if (configure) configure(parallel);
  int touching_here = 0;
  const auto bytes =
      flyAndRecord(parallel, scene, threads, steps, touching_here, with_boxes ? &boxes_b : nullptr);
  EXPECT_EQ(touching_here, touching);
  EXPECT_EQ(bytes.size(), reference.size());
  EXPECT_TRUE(bytes == reference) << threads << " threads";
  if (with_boxes) {
    EXPECT_EQ(boxes_a.bodies[1]->getActivationState(), ISLAND_SLEEPING);
    EXPECT_EQ(boxes_b.bodies[1]->getActivationState(), ISLAND_SLEEPING);
  }
  return parallel.solverPathCounts();
}

TEST(ParallelDynamicsWorld, BitIdenticalToBulletsOwnWorldOnOneAndTwoThreads) {
  const Scene scene = parseScene(kScene, "inline.toml");
  constexpr int kSteps = 300;
  for (int threads : {1, 2}) {
    int touching = 0;
    const SolverPathCounts paths = compareWithBullet(scene, threads, kSteps, false, touching);
    EXPECT_GT(touching, 10);  // birds really touched the box or the ground on some steps
    // The free path ran, with Bullet's solver for the birds in contact.
    EXPECT_GT(paths.with_contacts, 10) << threads;
    EXPECT_EQ(paths.bullet + paths.free + paths.with_contacts, kSteps) << threads;
  }
}

// Birds high above the ground and the box: every substep takes the free path alone.
TEST(ParallelDynamicsWorld, BitIdenticalWhenNoBodyTouchesAnything) {
  std::string text = kScene;
  const std::string low = "center = [0.0, 6.0, 0.0]";
  text.replace(text.find(low), low.size(), "center = [0.0, 45.0, 0.0]");
  constexpr int kSteps = 200;
  int touching = 0;
  const SolverPathCounts paths =
      compareWithBullet(parseScene(text, "inline.toml"), 2, kSteps, false, touching);
  EXPECT_EQ(touching, 0);
  EXPECT_EQ(paths.free, kSteps);
}

// A residual threshold (solver batches could stop at different iterations) or unsplit islands
// (they also solve no-response contacts): every substep goes to Bullet's islands.
TEST(ParallelDynamicsWorld, SolverSettingsTheFreePathCannotMatchFallBackToBullet) {
  const Scene scene = parseScene(kScene, "inline.toml");
  constexpr int kSteps = 40;
  const std::function<void(btDiscreteDynamicsWorld&)> settings[] = {
      [](btDiscreteDynamicsWorld& w) { w.getSolverInfo().m_leastSquaresResidualThreshold = 1e-6f; },
      [](btDiscreteDynamicsWorld& w) { w.getSimulationIslandManager()->setSplitIslands(false); }};
  for (const auto& configure : settings) {
    int touching = 0;
    const SolverPathCounts paths = compareWithBullet(scene, 2, kSteps, false, touching, configure);
    EXPECT_EQ(paths.bullet, kSteps);
  }
}

// With bodies that share an island (a box dropped on a box) and then fall asleep, the world
// hands those substeps to Bullet's islands and stays bit-identical.
TEST(ParallelDynamicsWorld, BitIdenticalWithATwoBodyIslandAndSleepingBodies) {
  constexpr int kSteps = 900;  // 4.5 s: the boxes land after ~0.6 s and sleep after ~2 s more
  int touching = 0;
  const SolverPathCounts paths =
      compareWithBullet(parseScene(kScene, "inline.toml"), 2, kSteps, true, touching);
  EXPECT_GT(paths.bullet, 100);                     // the stacked and the sleeping steps
  EXPECT_GT(paths.free + paths.with_contacts, 10);  // the first steps, before the boxes meet
}

}  // namespace
}  // namespace flock2
