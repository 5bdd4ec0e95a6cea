#include "flock2/bullet/parallel_world.hpp"

#include <LinearMath/btQuickprof.h>

#include <omp.h>

#include <algorithm>
#include <cassert>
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

}  // namespace flock2
