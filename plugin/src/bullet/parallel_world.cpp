#include "flock2/bullet/parallel_world.hpp"

#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <LinearMath/btQuickprof.h>

#include <omp.h>

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <typeinfo>
#include <utility>

namespace flock2 {
namespace {

// This thread's contiguous share of n bodies (first, count), the split schedule(static) makes,
// so each thread touches the same bodies in every stage and in the flock's own loops.
std::pair<int, int> share(int n) {
  const int threads = omp_get_num_threads(), t = omp_get_thread_num();
  const int base = n / threads, extra = n % threads;
  const int begin = t * base + std::min(t, extra);
  return {begin, base + (t < extra ? 1 : 0)};
}

}  // namespace

ParallelDynamicsWorld::ParallelDynamicsWorld(btDispatcher* dispatcher,
                                             btBroadphaseInterface* broadphase,
                                             btConstraintSolver* solver,
                                             btCollisionConfiguration* configuration, int threads)
    : btDiscreteDynamicsWorld(dispatcher, broadphase, solver, configuration) {
  setThreads(threads);
}

void ParallelDynamicsWorld::setThreads(int threads) {
  assert(threads >= 1);
  threads_ = std::max(1, threads);
}

bool ParallelDynamicsWorld::anyContinuous() const {
  if (!getDispatchInfo().m_useContinuous) return false;
  const int n = m_nonStaticRigidBodies.size();
  bool any = false;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(|| : any)
  for (int i = 0; i < n; ++i) {
    any = any || m_nonStaticRigidBodies[i]->getCcdSquareMotionThreshold() != 0;
  }
  return any;
}

void ParallelDynamicsWorld::applyGravity() {
  const int n = m_nonStaticRigidBodies.size();
  // Bullet's loop, one body per iteration.
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int i = 0; i < n; ++i) {
    btRigidBody* body = m_nonStaticRigidBodies[i];
    if (body->isActive()) body->applyGravity();
  }
}

void ParallelDynamicsWorld::clearForces() {
  const int n = m_nonStaticRigidBodies.size();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int i = 0; i < n; ++i) m_nonStaticRigidBodies[i]->clearForces();
}

void ParallelDynamicsWorld::predictUnconstraintMotion(btScalar time_step) {
  CProfileSample zone("predictUnconstraintMotion");
  const int n = m_nonStaticRigidBodies.size();
  // Damping, then the transform the body would reach without constraints (Bullet's own loop).
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int i = 0; i < n; ++i) {
    btRigidBody* body = m_nonStaticRigidBodies[i];
    if (body->isStaticOrKinematicObject()) continue;
    body->applyDamping(time_step);
    body->predictIntegratedTransform(time_step, body->getInterpolationWorldTransform());
  }
}

void ParallelDynamicsWorld::createPredictiveContacts(btScalar time_step) {
  const int n = m_nonStaticRigidBodies.size();
  if (threads_ == 1 || n == 0 || anyContinuous()) {
    btDiscreteDynamicsWorld::createPredictiveContacts(time_step);
    return;
  }
  CProfileSample zone("createPredictiveContacts");
  releasePredictiveContacts();
  btRigidBody** bodies = &m_nonStaticRigidBodies[0];
#pragma omp parallel num_threads(threads_)
  {
    const auto [begin, count] = share(n);
    if (count > 0) createPredictiveContactsInternal(bodies + begin, count, time_step);
  }
}

void ParallelDynamicsWorld::integrateTransforms(btScalar time_step) {
  const int n = m_nonStaticRigidBodies.size();
  if (threads_ == 1 || n == 0 || m_applySpeculativeContactRestitution || anyContinuous()) {
    btDiscreteDynamicsWorld::integrateTransforms(time_step);
    return;
  }
  CProfileSample zone("integrateTransforms");
  btRigidBody** bodies = &m_nonStaticRigidBodies[0];
#pragma omp parallel num_threads(threads_)
  {
    const auto [begin, count] = share(n);
    if (count > 0) integrateTransformsInternal(bodies + begin, count, time_step);
  }
}

void ParallelDynamicsWorld::updateAabbs() {
  const int n = m_collisionObjects.size();
  if (!bypass_ || threads_ == 1 || n == 0) {
    btCollisionWorld::updateAabbs();
    return;
  }
  CProfileSample zone("updateAabbs");
  if (aabb_min_.size() < n) {
    aabb_min_.resize(n);
    aabb_max_.resize(n);
  }
  const bool continuous = getDispatchInfo().m_useContinuous;
  const btVector3 threshold(gContactBreakingThreshold, gContactBreakingThreshold,
                            gContactBreakingThreshold);
  btCollisionObject** objects = &m_collisionObjects[0];
  btVector3* lo = &aabb_min_[0];
  btVector3* hi = &aabb_max_[0];
  // The box of the current and of the predicted transform, widened by the contact threshold
  // (btCollisionWorld::updateSingleAabb's arithmetic, in its order).
  const auto bounds = [&](int i) {
    const btCollisionObject* o = objects[i];
    o->getCollisionShape()->getAabb(o->getWorldTransform(), lo[i], hi[i]);
    lo[i] -= threshold;
    hi[i] += threshold;
    if (continuous && o->getInternalType() == btCollisionObject::CO_RIGID_BODY &&
        !o->isStaticOrKinematicObject()) {
      btVector3 lo2, hi2;
      o->getCollisionShape()->getAabb(o->getInterpolationWorldTransform(), lo2, hi2);
      lo2 -= threshold;
      hi2 += threshold;
      lo[i].setMin(lo2);
      hi[i].setMax(hi2);
    }
  };
  if (computed_.size() < std::size_t(n)) computed_.resize(std::size_t(n));
  std::uint8_t* computed = computed_.data();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int i = 0; i < n; ++i) {
    computed[i] = m_forceUpdateAllAabbs || objects[i]->isActive();
    if (computed[i] != 0) bounds(i);
  }
  // The broadphase in Bullet's order: tree updates, stage lists and new pairs are serial.
  btBroadphaseInterface* broadphase = getBroadphase();
  for (int i = 0; i < n; ++i) {
    btCollisionObject* o = objects[i];
    if (!(m_forceUpdateAllAabbs || o->isActive())) continue;
    if (computed[i] == 0) bounds(i);  // woken by a pair callback during this loop
    if (o->isStaticObject() || (hi[i] - lo[i]).length2() < btScalar(1e12)) {
      broadphase->setAabb(o->getBroadphaseHandle(), lo[i], hi[i], m_dispatcher1);
    } else {
      o->setActivationState(DISABLE_SIMULATION);  // Bullet's response to an overflowing box
    }
  }
}

ParallelDynamicsWorld::SolvePath ParallelDynamicsWorld::choosePath() {
  // Bullet's own sequential-impulse solver exactly (a subclass may override what the free path
  // does in its stead), solving island by island (unsplit islands also solve no-response
  // contacts), stopping only at a zero residual (so batching islands changes nothing).
  const btContactSolverInfo& info = getSolverInfo();
  if (!bypass_ || m_constraints.size() != 0 ||
      typeid(*m_constraintSolver) != typeid(btSequentialImpulseConstraintSolver) ||
      !getSimulationIslandManager()->getSplitIslands() ||
      info.m_leastSquaresResidualThreshold != 0 ||
      (info.m_solverMode & SOLVER_RANDMIZE_ORDER) != 0) {
    return SolvePath::kBullet;
  }
  // Every moving object a rigid body the world integrates (in m_nonStaticRigidBodies), awake
  // and with mass, so Bullet's islands would neither sleep nor skip it.
  const int objects = m_collisionObjects.size();
  bool unusual = false;
  int moving_objects = 0, moving_listed = 0;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(|| : unusual) \
    reduction(+ : moving_objects)
  for (int i = 0; i < objects; ++i) {
    const btCollisionObject* o = m_collisionObjects[i];
    if (o->isStaticOrKinematicObject()) continue;
    const btRigidBody* b = btRigidBody::upcast(o);
    const int state = o->getActivationState();
    unusual = unusual || b == nullptr || (state != ACTIVE_TAG && state != DISABLE_DEACTIVATION) ||
              b->getInvMass() == 0;
    ++moving_objects;
  }
  // The world's body list: every moving object in it, and none with CCD (anyContinuous()).
  const int bodies = m_nonStaticRigidBodies.size();
  const bool continuous = getDispatchInfo().m_useContinuous;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(|| : unusual) \
    reduction(+ : moving_listed)
  for (int i = 0; i < bodies; ++i) {
    const btRigidBody* b = m_nonStaticRigidBodies[i];
    moving_listed += !b->isStaticOrKinematicObject();
    unusual = unusual || (continuous && b->getCcdSquareMotionThreshold() != 0);
  }
  if (unusual || moving_objects != moving_listed) return SolvePath::kBullet;
  // Contact manifolds: each may join one dynamic rigid body to static geometry, once per body.
  if (in_contact_.size() < std::size_t(m_collisionObjects.size())) {
    in_contact_.resize(m_collisionObjects.size(), 0);
  }
  const int manifolds = m_dispatcher1->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    btPersistentManifold* manifold = m_dispatcher1->getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    // Bullet's island build wakes what a kinematic body touches.
    if (a->isKinematicObject() || b->isKinematicObject()) return SolvePath::kBullet;
    if (manifold->getNumContacts() == 0 || !m_dispatcher1->needsResponse(a, b)) continue;
    const bool a_moves = !a->isStaticOrKinematicObject(), b_moves = !b->isStaticOrKinematicObject();
    if (a_moves == b_moves) return SolvePath::kBullet;  // two moving bodies: a shared island
    btCollisionObject* mover = const_cast<btCollisionObject*>(a_moves ? a : b);
    if (btRigidBody::upcast(mover) == nullptr) return SolvePath::kBullet;
    std::uint8_t& mark = in_contact_[mover->getWorldArrayIndex()];
    if (mark != 0) return SolvePath::kBullet;  // a second manifold: Bullet's order within it
    mark = 1;
    contact_bodies_.push_back(mover);
    contact_manifolds_.push_back(manifold);
  }
  return contact_bodies_.size() == 0 ? SolvePath::kFree : SolvePath::kFreeWithContacts;
}

void ParallelDynamicsWorld::clearContacts() {
  for (int i = 0; i < contact_bodies_.size(); ++i) {
    in_contact_[contact_bodies_[i]->getWorldArrayIndex()] = 0;
  }
  contact_bodies_.resize(0);
  contact_manifolds_.resize(0);
}

void ParallelDynamicsWorld::calculateSimulationIslands() {
  clearContacts();
  path_ = choosePath();
  if (path_ == SolvePath::kBullet) {
    clearContacts();
    btDiscreteDynamicsWorld::calculateSimulationIslands();
  }
}

void ParallelDynamicsWorld::solveConstraints(btContactSolverInfo& solver_info) {
  if (path_ == SolvePath::kBullet) {
    ++path_counts_.bullet;
    btDiscreteDynamicsWorld::solveConstraints(solver_info);
    return;
  }
  CProfileSample zone("solveConstraints (free bodies)");
  path_ = SolvePath::kBullet;  // chosen again by the next substep's island stage
  const int n = m_nonStaticRigidBodies.size();
  const btScalar dt = solver_info.m_timeStep;
  const btScalar max_gyro = solver_info.m_maxGyroscopicForce;
  const std::uint8_t* in_contact = in_contact_.data();
  // What btSequentialImpulseConstraintSolver does to a body without constraints: initSolverBody's
  // external impulses, convertBodies' gyroscopic term, writeBackBodies' velocities (with the zero
  // solver delta added first, as there).
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int i = 0; i < n; ++i) {
    btRigidBody* b = m_nonStaticRigidBodies[i];
    b->setCompanionId(-1);
    b->setHitFraction(btScalar(1.));
    if (b->isStaticOrKinematicObject() || in_contact[b->getWorldArrayIndex()] != 0) continue;
    const btScalar inv_mass = b->getInvMass();
    const btVector3 force_impulse = b->getTotalForce() * inv_mass * dt;
    btVector3 torque_impulse = b->getTotalTorque() * b->getInvInertiaTensorWorld() * dt;
    const int flags = b->getFlags();
    if ((flags & BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT) != 0) {
      torque_impulse -=
          b->computeGyroscopicForceExplicit(max_gyro) * b->getInvInertiaTensorWorld() * dt;
    }
    if ((flags & BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD) != 0) {
      torque_impulse += b->computeGyroscopicImpulseImplicit_World(dt);
    }
    if ((flags & BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY) != 0) {
      torque_impulse += b->computeGyroscopicImpulseImplicit_Body(dt);
    }
    const btVector3 no_delta(0, 0, 0);
    b->setLinearVelocity((b->getLinearVelocity() + no_delta) + force_impulse);
    b->setAngularVelocity((b->getAngularVelocity() + no_delta) + torque_impulse);
  }
  if (contact_bodies_.size() == 0) {
    ++path_counts_.free;
    return;
  }
  // The bodies in contact: Bullet's solver, one island per body, as its islands would give.
  ++path_counts_.with_contacts;
  m_constraintSolver->prepareSolve(getNumCollisionObjects(), m_dispatcher1->getNumManifolds());
  m_constraintSolver->solveGroup(&contact_bodies_[0], contact_bodies_.size(),
                                 &contact_manifolds_[0], contact_manifolds_.size(), nullptr, 0,
                                 solver_info, m_debugDrawer, m_dispatcher1);
  m_constraintSolver->allSolved(solver_info, m_debugDrawer);
  clearContacts();
}

}  // namespace flock2
