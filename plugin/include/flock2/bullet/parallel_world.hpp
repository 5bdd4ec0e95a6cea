#pragma once
// A btDiscreteDynamicsWorld whose per-body stages run on several threads.

#include <btBulletDynamicsCommon.h>

#include <cstdint>
#include <vector>

namespace flock2 {

/// How often each solver path ran (substeps), for tests and the benchmark.
struct SolverPathCounts {
  long long bullet = 0;         ///< Bullet's own islands and solver for every body
  long long free = 0;           ///< no contact anywhere: every body integrated by the free path
  long long with_contacts = 0;  ///< free path, plus Bullet's solver for the bodies in contact
};

/// Drop-in btDiscreteDynamicsWorld that runs the per-body work of a substep on up to
/// `threads()` OpenMP threads and hands Bullet's serial machinery only what needs it:
/// - applyGravity, clearForces, predictUnconstraintMotion (damping and the predicted transform),
/// createPredictiveContacts
///   and integrateTransforms: Bullet's own per-body code, each thread on its share of bodies
///   (Bullet's header marks the last two "can be called in parallel").
/// - updateAabbs: the new AABBs in parallel, then Bullet's broadphase `setAabb` for every
///   object in Bullet's order, on the calling thread (tree updates and pair creation stay serial).
/// - calculateSimulationIslands and solveConstraints: a body that touches nothing needs from
///   Bullet's sequential-impulse solver only v += F/m dt and w += I^-1 (tau - gyro) dt. When no
///   constraint exists and every contact manifold joins one dynamic body to static geometry,
///   and each such body has one manifold, the world skips the island build, integrates the free
///   bodies with the solver's own arithmetic in parallel, and gives only the bodies in contact
///   with their manifolds to the solver. Otherwise Bullet's islands and solver run for all.
/// Results are bit-identical to btDiscreteDynamicsWorld at any thread count (tested with birds
/// touching the ground and a box, stacked boxes and sleeping bodies).
///
/// Contract: the parallel paths run only while no non-static body has continuous collision
/// detection on (a non-zero CCD motion threshold) and speculative contact restitution is off;
/// otherwise a stage falls back to Bullet's own serial loop, whose sweep tests share the
/// broadphase's ray stack. The free path also needs the solver to be exactly Bullet's
/// btSequentialImpulseConstraintSolver (not a subclass) without SOLVER_RANDMIZE_ORDER and with a
/// zero residual threshold, split islands (Bullet's default), every moving collision object a
/// rigid body added with addRigidBody, awake (ACTIVE_TAG or DISABLE_DEACTIVATION) and with a
/// non-zero mass, and no kinematic body in a manifold; otherwise that substep uses Bullet's
/// islands. Collision shapes' getAabb must be safe to call from several threads at once
/// (Bullet's own shapes only read). What the free path leaves as it was, with no effect on the
/// motion: the island tags (Bullet reads them only inside its island manager, which recomputes
/// them whenever it runs), static and kinematic objects' companion ids and hit fractions, the
/// bodies' update revision (Bullet's write-back bumps it by setting an unchanged transform),
/// the solver's analytics, and the one-time "Overflow in AABB" debug-drawer warning. This file
/// is compiled with -ffp-contract=off, so no fused multiply-add changes the solver's rounding.
/// Flocks work in any btDiscreteDynamicsWorld; this one is only faster.
class ParallelDynamicsWorld : public btDiscreteDynamicsWorld {
 public:
  /// The same arguments as btDiscreteDynamicsWorld, plus the thread count (>= 1).
  ParallelDynamicsWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                        btConstraintSolver* solver, btCollisionConfiguration* configuration,
                        int threads);

  /// Threads the per-body stages use (>= 1; 1 runs them serially, as Bullet does).
  void setThreads(int threads);
  int threads() const { return threads_; }

  /// Turns the free-body solver path and the parallel AABB update on (the default) or off
  /// (Bullet's own islands, solver and updateAabbs; for measuring what they save).
  void setBypassEnabled(bool enabled) { bypass_ = enabled; }
  bool bypassEnabled() const { return bypass_; }

  /// Substeps run by each solver path since construction.
  const SolverPathCounts& solverPathCounts() const { return path_counts_; }

  void solveConstraints(btContactSolverInfo& solver_info) override;
  void updateAabbs() override;
  void applyGravity() override;
  void clearForces() override;

 protected:
  void predictUnconstraintMotion(btScalar time_step) override;
  void createPredictiveContacts(btScalar time_step) override;
  void calculateSimulationIslands() override;
  void integrateTransforms(btScalar time_step) override;

 private:
  enum class SolvePath { kBullet, kFree, kFreeWithContacts };

  // True when some non-static body would take Bullet's CCD branch (then stages run serially).
  bool anyContinuous() const;
  // Which path this substep's solve takes; fills contact_bodies_/contact_manifolds_ and marks
  // in_contact_ for the free-with-contacts path.
  SolvePath choosePath();
  // Clears the in_contact_ marks and the contact lists.
  void clearContacts();

  int threads_;
  bool bypass_ = true;
  SolvePath path_ = SolvePath::kBullet;
  SolverPathCounts path_counts_;
  // Dynamic bodies in contact and their manifolds (one each), for the solver.
  btAlignedObjectArray<btCollisionObject*> contact_bodies_;
  btAlignedObjectArray<btPersistentManifold*> contact_manifolds_;
  // 1 for a collision object (by world array index) in contact_bodies_.
  std::vector<std::uint8_t> in_contact_;
  // AABBs computed in parallel before the serial broadphase update, by world array index.
  btAlignedObjectArray<btVector3> aabb_min_, aabb_max_;
  std::vector<std::uint8_t> computed_;  // 1 where the parallel pass computed that AABB
};

}  // namespace flock2
