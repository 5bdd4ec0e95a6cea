#pragma once
// A btDiscreteDynamicsWorld whose per-body stages run on several threads.

#include <btBulletDynamicsCommon.h>

namespace flock2 {

/// Drop-in btDiscreteDynamicsWorld that runs the three per-body loops of a substep on up to
/// `threads()` OpenMP threads: predictUnconstraintMotion (damping and the predicted
/// transform), createPredictiveContacts and integrateTransforms. Debian's Bullet is built
/// single-threaded (docs/design.md, "Measured facts about Bullet 3.24"); these loops touch one
/// body per iteration, and Bullet's header marks createPredictiveContactsInternal and
/// integrateTransformsInternal "can be called in parallel", so results are bit-identical to
/// btDiscreteDynamicsWorld at any thread count (tested).
///
/// Contract: the parallel paths run only while no non-static body has continuous collision
/// detection on (a non-zero CCD motion threshold) and speculative contact restitution is off;
/// otherwise a stage falls back to Bullet's own serial loop, whose sweep tests share the
/// broadphase's ray stack. Everything else (collision detection, islands, the solver) is
/// Bullet's, on the calling thread. Flocks work in any btDiscreteDynamicsWorld; this one is
/// only faster.
class ParallelDynamicsWorld : public btDiscreteDynamicsWorld {
 public:
  /// The same arguments as btDiscreteDynamicsWorld, plus the thread count (>= 1).
  ParallelDynamicsWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                        btConstraintSolver* solver, btCollisionConfiguration* configuration,
                        int threads);

  /// Threads the per-body stages use (>= 1; 1 runs them serially, as Bullet does).
  void setThreads(int threads);
  int threads() const { return threads_; }

 protected:
  void predictUnconstraintMotion(btScalar time_step) override;
  void createPredictiveContacts(btScalar time_step) override;
  void integrateTransforms(btScalar time_step) override;

 private:
  // True when some non-static body would take Bullet's CCD branch (then stages run serially).
  bool anyContinuous() const;

  int threads_;
};

}  // namespace flock2
