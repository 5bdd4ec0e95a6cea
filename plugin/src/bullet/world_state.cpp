#include "flock2/bullet/world_state.hpp"

#include <btBulletDynamicsCommon.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace flock2 {
namespace {

void putVector3(StateWriter& out, const btVector3& v) {
  for (int k = 0; k < 4; ++k) out.put(v.m_floats[k]);
}
btVector3 getVector3(StateReader& in) {
  btVector3 v;
  for (int k = 0; k < 4; ++k) v.m_floats[k] = in.get<btScalar>();
  return v;
}

void putTransform(StateWriter& out, const btTransform& t) {
  for (int r = 0; r < 3; ++r) putVector3(out, t.getBasis()[r]);
  putVector3(out, t.getOrigin());
}
btTransform getTransform(StateReader& in) {
  btTransform t;
  for (int r = 0; r < 3; ++r) t.getBasis()[r] = getVector3(in);
  t.getOrigin() = getVector3(in);
  return t;
}

// Every field of a contact point but the user pointer (always null here: no contact callbacks).
void putPoint(StateWriter& out, const btManifoldPoint& p) {
  for (const btVector3* v :
       {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA,
        &p.m_normalWorldOnB, &p.m_lateralFrictionDir1, &p.m_lateralFrictionDir2}) {
    putVector3(out, *v);
  }
  for (const btScalar s :
       {p.m_distance1, p.m_combinedFriction, p.m_combinedRollingFriction,
        p.m_combinedSpinningFriction, p.m_combinedRestitution, p.m_appliedImpulse, p.m_prevRHS,
        p.m_appliedImpulseLateral1, p.m_appliedImpulseLateral2, p.m_contactMotion1,
        p.m_contactMotion2, p.m_contactCFM, p.m_contactERP, p.m_frictionCFM}) {
    out.put(s);
  }
  for (const int i :
       {p.m_partId0, p.m_partId1, p.m_index0, p.m_index1, p.m_contactPointFlags, p.m_lifeTime}) {
    out.put(std::int32_t(i));
  }
}
btManifoldPoint getPoint(StateReader& in) {
  btManifoldPoint p;
  for (btVector3* v :
       {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA,
        &p.m_normalWorldOnB, &p.m_lateralFrictionDir1, &p.m_lateralFrictionDir2}) {
    *v = getVector3(in);
  }
  for (btScalar* s :
       {&p.m_distance1, &p.m_combinedFriction, &p.m_combinedRollingFriction,
        &p.m_combinedSpinningFriction, &p.m_combinedRestitution, &p.m_appliedImpulse, &p.m_prevRHS,
        &p.m_appliedImpulseLateral1, &p.m_appliedImpulseLateral2, &p.m_contactMotion1,
        &p.m_contactMotion2, &p.m_contactCFM, &p.m_contactERP, &p.m_frictionCFM}) {
    *s = in.get<btScalar>();
  }
  for (int* i : {&p.m_partId0, &p.m_partId1, &p.m_index0, &p.m_index1, &p.m_contactPointFlags,
                 &p.m_lifeTime}) {
    *i = int(in.get<std::int32_t>());
  }
  p.m_userPersistentData = nullptr;
  return p;
}

bool isDynamic(const btCollisionObject* o) {
  return btRigidBody::upcast(o) != nullptr && !o->isStaticOrKinematicObject();
}

}  // namespace

void makeWorldOrderIndependent(btDiscreteDynamicsWorld& world) {
  world.getDispatchInfo().m_deterministicOverlappingPairs = true;
}

void saveWorldState(const btDiscreteDynamicsWorld& world, StateWriter& out) {
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  out.section("BODY");
  out.put(std::int32_t(objects.size()));
  std::int32_t dynamic = 0;
  for (int i = 0; i < objects.size(); ++i) dynamic += isDynamic(objects[i]);
  out.put(dynamic);
  for (int i = 0; i < objects.size(); ++i) {
    if (!isDynamic(objects[i])) continue;
    const btRigidBody& b = *btRigidBody::upcast(objects[i]);
    // A sleeping body's contacts are not processed, so a rebuilt world would not recreate
    // their manifolds.
    if (b.getActivationState() == ISLAND_SLEEPING) {
      throw CheckpointError("object " + std::to_string(i) +
                            " of the world is asleep: checkpoints need bodies that never sleep "
                            "(DISABLE_DEACTIVATION, as every bird and predator has)");
    }
    out.put(std::int32_t(i));
    putTransform(out, b.getCenterOfMassTransform());
    putVector3(out, b.getLinearVelocity());
    putVector3(out, b.getAngularVelocity());
    out.put(std::int32_t(b.getActivationState()));
    out.put(b.getDeactivationTime());
  }
  out.section("MANI");
  // Read only; Bullet declares the accessor non-const.
  btDispatcher& dispatcher = *const_cast<btDiscreteDynamicsWorld&>(world).getDispatcher();
  std::int32_t with_points = 0;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m)
    with_points += dispatcher.getManifoldByIndexInternal(m)->getNumContacts() > 0;
  out.put(with_points);
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    if (manifold.getNumContacts() == 0) continue;
    out.put(std::int32_t(manifold.getBody0()->getWorldArrayIndex()));
    out.put(std::int32_t(manifold.getBody1()->getWorldArrayIndex()));
    out.put(std::int32_t(manifold.getNumContacts()));
    for (int k = 0; k < manifold.getNumContacts(); ++k) putPoint(out, manifold.getContactPoint(k));
  }
}

void restoreWorldState(btDiscreteDynamicsWorld& world, StateReader& in, bool contacts) {
  btCollisionObjectArray& objects = world.getCollisionObjectArray();
  in.section("BODY");
  const auto count = in.get<std::int32_t>();
  if (count != objects.size()) {
    throw CheckpointError(in.what() + ": the checkpoint's world has " + std::to_string(count) +
                          " objects, this one " + std::to_string(objects.size()) +
                          ": it belongs to another scene");
  }
  const auto dynamic = in.get<std::int32_t>();
  for (std::int32_t d = 0; d < dynamic; ++d) {
    const auto i = in.get<std::int32_t>();
    if (i < 0 || i >= objects.size() || !isDynamic(objects[i])) {
      throw CheckpointError(in.what() + ": corrupt checkpoint: object " + std::to_string(i) +
                            " is not a dynamic body of this world");
    }
    btRigidBody& b = *btRigidBody::upcast(objects[i]);
    const btTransform t = getTransform(in);
    b.setLinearVelocity(getVector3(in));
    b.setAngularVelocity(getVector3(in));
    b.setCenterOfMassTransform(t);  // after the velocities: it copies them for interpolation
    b.forceActivationState(int(in.get<std::int32_t>()));
    b.setDeactivationTime(in.get<btScalar>());
    world.updateSingleAabb(&b);
  }
  // Every pair that overlaps now gets its algorithm and its manifold; then only the
  // checkpoint's contact points stay.
  in.section("MANI");
  world.performDiscreteCollisionDetection();
  btDispatcher& dispatcher = *world.getDispatcher();
  std::map<std::pair<int, int>, btPersistentManifold*> by_bodies;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    manifold->clearManifold();
    const std::pair<int, int> bodies{manifold->getBody0()->getWorldArrayIndex(),
                                     manifold->getBody1()->getWorldArrayIndex()};
    if (!by_bodies.emplace(bodies, manifold).second) {
      throw CheckpointError(in.what() + ": objects " + std::to_string(bodies.first) + " and " +
                            std::to_string(bodies.second) +
                            " have two contact manifolds (a compound shape): checkpoints do not "
                            "support compound shapes");
    }
  }
  const auto manifolds = in.get<std::int32_t>();
  for (std::int32_t m = 0; m < manifolds; ++m) {
    const int a = in.get<std::int32_t>(), b = in.get<std::int32_t>();
    const auto points = in.get<std::int32_t>();
    if (points < 1 || points > MANIFOLD_CACHE_SIZE) {
      throw CheckpointError(in.what() + ": corrupt checkpoint: a manifold with " +
                            std::to_string(points) + " contact points");
    }
    const auto found = by_bodies.find({a, b});
    if (found == by_bodies.end()) {
      throw CheckpointError(in.what() + ": the checkpoint has contacts between objects " +
                            std::to_string(a) + " and " + std::to_string(b) +
                            ", which do not overlap in the restored world");
    }
    for (std::int32_t k = 0; k < points; ++k) {
      const btManifoldPoint p = getPoint(in);
      if (contacts) found->second->addManifoldPoint(p);
    }
  }
}

}  // namespace flock2
