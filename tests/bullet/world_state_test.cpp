// saveWorldState / restoreWorldState: a world rebuilt from a checkpoint steps like the original,
// bit for bit, with bodies resting on the ground and on each other (persistent contacts, warm
// starting, islands of several manifolds); without the contact points it does not.
#include "flock2/bullet/world_state.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

namespace flock2 {
namespace {

// A ground box and a pile of boxes and spheres dropped onto it and onto each other.
struct Pile {
  explicit Pile(int bodies = 12, bool sleep = false)
      : dispatcher(&config), world(&dispatcher, &broadphase, &solver, &config) {
    world.setGravity(btVector3(0, -9.8f, 0));
    makeWorldOrderIndependent(world);
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(20, 1, 20)));
    add(0, btVector3(0, -1, 0), shapes.back().get());
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(0.5f, 0.5f, 0.5f)));
    shapes.push_back(std::make_unique<btSphereShape>(0.4f));
    for (int i = 0; i < bodies; ++i) {
      // Two columns, staggered, so bodies land on each other and slide off.
      const btVector3 at(0.3f * float(i % 3) - 0.3f, 0.6f + 1.05f * float(i), 0.2f * float(i % 2));
      add(1, at, shapes[1 + std::size_t(i % 2)].get());
      if (!sleep) this->bodies.back()->setActivationState(DISABLE_DEACTIVATION);  // as birds
    }
  }
  void add(float mass, const btVector3& at, btCollisionShape* shape) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform.setOrigin(at);
    info.m_friction = 0.6f;
    bodies.push_back(std::make_unique<btRigidBody>(info));
    world.addRigidBody(bodies.back().get());
  }
  void step(int n) {
    for (int i = 0; i < n; ++i) world.stepSimulation(0.005f, 1, 0.005f);
  }
  // Every body's transform and velocities, as bytes.
  std::vector<unsigned char> state() const {
    std::vector<unsigned char> out;
    for (const auto& b : bodies) {
      const btTransform& t = b->getCenterOfMassTransform();
      const btVector3 parts[] = {t.getBasis()[0], t.getBasis()[1],        t.getBasis()[2],
                                 t.getOrigin(),   b->getLinearVelocity(), b->getAngularVelocity()};
      for (const btVector3& v : parts) {
        const auto* p = reinterpret_cast<const unsigned char*>(v.m_floats);
        out.insert(out.end(), p, p + 3 * sizeof(btScalar));
      }
    }
    return out;
  }
  int contacts() const {
    int n = 0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m)
      n += const_cast<btCollisionDispatcher&>(dispatcher)
               .getManifoldByIndexInternal(m)
               ->getNumContacts();
    return n;
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
};

std::vector<unsigned char> saved(const Pile& pile) {
  StateWriter out;
  saveWorldState(pile.world, out);
  return out.bytes();
}

// A pile flown 800 steps (fallen, landed, sliding off each other: contacts everywhere), saved,
// and flown 400 more; and a new pile restored from the save and flown 400: both end states.
struct Continued {
  std::vector<unsigned char> original, restored;
};
Continued continueBoth(bool contacts) {
  Pile original;
  original.step(800);
  EXPECT_GT(original.contacts(), 30);
  const std::vector<unsigned char> bytes = saved(original);
  original.step(400);
  Pile restored;
  StateReader in(bytes.data(), bytes.size(), "test");
  restoreWorldState(restored.world, in, contacts);
  in.expectEnd();
  restored.step(400);
  return {original.state(), restored.state()};
}

TEST(WorldState, ARestoredWorldStepsBitForBitLikeTheOriginal) {
  const Continued c = continueBoth(true);
  EXPECT_TRUE(c.restored == c.original);
}

TEST(WorldState, WithoutTheContactPointsTheRestoredWorldDiverges) {
  // The warm-starting impulses and the persistent points are state: dropping them changes the
  // result, so the test above does check something.
  const Continued c = continueBoth(false);
  EXPECT_FALSE(c.restored == c.original);
}

TEST(WorldState, AnotherWorldIsRefused) {
  Pile original;
  original.step(10);
  const std::vector<unsigned char> bytes = saved(original);
  Pile other(5);
  StateReader in(bytes.data(), bytes.size(), "test");
  try {
    restoreWorldState(other.world, in);
    FAIL() << "restored into a world of other objects";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another scene"), std::string::npos) << e.what();
  }
}

TEST(WorldState, ASleepingBodyIsRefused) {
  Pile sleepy(3, /*sleep=*/true);
  sleepy.step(1200);  // 6 s: at rest for more than Bullet's 2 s, so asleep
  StateWriter out;
  EXPECT_THROW(saveWorldState(sleepy.world, out), CheckpointError);
}

TEST(WorldState, ATruncatedStateIsRefused) {
  Pile original;
  original.step(100);
  std::vector<unsigned char> bytes = saved(original);
  bytes.resize(bytes.size() - 7);
  Pile restored;
  StateReader in(bytes.data(), bytes.size(), "test");
  EXPECT_THROW(restoreWorldState(restored.world, in), CheckpointError);
}

}  // namespace
}  // namespace flock2
