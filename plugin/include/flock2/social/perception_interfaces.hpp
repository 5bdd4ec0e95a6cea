#pragma once
// The extension points of a flock's perception, in one place: what a perception stage may read
// in a substep (SubstepView), and the three kinds of stage a flock calls from Bullet's substep
// (the flock's own contract with Bullet is in flock2/bullet/flock.hpp):
// - TurnDemandSource: every bird's turn demand (the Flock2 perception, HeadingHold, Hunter);
// - TurnDemandTerm: an extra term added to the demands through a DemandChain (obstacles,
//   predators);
// - SocialForceSource: every bird's social force, for force-based models (the Reynolds
//   baseline).
// Lifecycle of each: constructed and handed to the flock at set-up; resize(birds) whenever the
// bird count changes (never inside a substep); then one call per substep from the flock's
// pre-tick hook. None may allocate inside the substep.

#include <cstddef>
#include <span>

#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/flight/attitude_controller.hpp"
#include "flock2/io/state_stream.hpp"
#include "flock2/neighbours/neighbourhood.hpp"

namespace flock2 {

/// What a demand source may read in one substep.
struct SubstepView {
  const FlockSnapshot& snapshot;    ///< bird states at the start of the substep
  const Neighbourhood* neighbours;  ///< this substep's neighbours; null without a search
  double time;                      ///< simulated time at the start of the substep [s]
  double dt;                        ///< substep length [s]
  int threads;                      ///< threads the source may use for its own loops
};

/// Computes every bird's turn demand for one substep.
///
/// Contract: Flock calls computeDemands() once per Bullet substep, from inside the world's
/// pre-tick callback, on the thread that called stepSimulation(), after it has gathered the
/// snapshot (the state at the start of the substep) and searched neighbours, and before it
/// computes any force. The implementation must write demands[i] for every bird
/// i < view.snapshot.size() from the view alone (synchronous update: the result must not
/// depend on bird order or thread count), may keep its own per-bird telemetry, and must not
/// change the flock or the world. Its only Bullet calls may be read-only queries that are safe
/// on many threads (ObstacleField::castRay: btCollisionWorld::rayTestSingle per obstacle).
class TurnDemandSource {
 public:
  virtual ~TurnDemandSource() = default;

  /// Lifecycle: called at set-up, never inside a substep, with the flock's bird count each time
  /// it changes (Flock::addBird, and setDemandSource for birds added before). The source sizes
  /// its per-bird state here (keeping the state of birds it already has), so the substep
  /// allocates nothing. Default: no per-bird state.
  virtual void resize(std::size_t birds) { (void)birds; }

  /// Fills `demands` (one per bird, same order as the snapshot).
  virtual void computeDemands(const SubstepView& view, std::span<TurnDemand> demands) = 0;

  /// Two-stage form, for a source whose demand is a mapping of its summed turn terms (Flock2's
  /// integrating reading, where the terms are increments of each bird's targets): computeTerms()
  /// writes the summed terms T, mapTerms() turns T into the demand in place, and
  /// computeDemands() is the two in a row. DemandChain calls them separately so its extra terms
  /// join T before the mapping. Same contract as computeDemands(); mapTerms() runs once after
  /// each computeTerms(), in the same substep. Defaults: the demand is T itself.
  virtual void computeTerms(const SubstepView& view, std::span<TurnDemand> terms) {
    computeDemands(view, terms);
  }
  /// See computeTerms(). The default leaves T as the demand.
  virtual void mapTerms(const SubstepView& view, std::span<TurnDemand> terms) {
    (void)view;
    (void)terms;
  }

  /// Checkpoints: writes the state this source carries from one substep to the next (integrating
  /// targets, a delay line), and reads it back into one set up the same way. Called between
  /// substeps only. Default: no state carried over; a source that keeps some must override both.
  virtual void saveState(StateWriter& out) const { (void)out; }
  /// See saveState(). Throws CheckpointError when what it reads does not fit (another bird count).
  virtual void loadState(StateReader& in) { (void)in; }
};

/// Computes every bird's social force for one substep, for force-based models (docs/design.md,
/// "The Reynolds baseline"). Same contract as TurnDemandSource: called once per substep from
/// the pre-tick callback after gather and neighbours, writes forces[i] [N] for every bird from
/// the view alone, never calls into Bullet.
class SocialForceSource {
 public:
  virtual ~SocialForceSource() = default;
  /// Lifecycle, as TurnDemandSource::resize (Flock::addBird, setForceSource).
  virtual void resize(std::size_t birds) { (void)birds; }
  /// Fills `forces` (one per bird, same order as the snapshot) [N].
  virtual void computeForces(const SubstepView& view, std::span<Vec3> forces) = 0;

  /// Checkpoints: writes the state this source carries from one substep to the next (integrating
  /// targets, a delay line), and reads it back into one set up the same way. Called between
  /// substeps only. Default: no state carried over; a source that keeps some must override both.
  virtual void saveState(StateWriter& out) const { (void)out; }
  /// See saveState(). Throws CheckpointError when what it reads does not fit (another bird count).
  virtual void loadState(StateReader& in) { (void)in; }
};

/// One extra perception term that adds to every bird's turn demand.
///
/// Contract: called by DemandChain once per substep, from the flock's pre-tick hook, after the
/// base source has written its summed terms (TurnDemandSource::computeTerms) and before the base
/// maps them into demands (mapTerms); it adds its own term to demands[i] for every bird
/// i < view.snapshot.size(), from the view and its own read-only inputs alone (the result must
/// not depend on bird order or thread count). It may make read-only, thread-safe Bullet queries
/// (ObstacleField::castRay) but must not step, add to or remove from the world.
class TurnDemandTerm {
 public:
  virtual ~TurnDemandTerm() = default;
  /// Lifecycle, as TurnDemandSource::resize (called through DemandChain::resize and add).
  virtual void resize(std::size_t birds) { (void)birds; }
  /// Adds this term's demand to `demands` (one per bird, same order as the snapshot).
  virtual void addDemands(const SubstepView& view, std::span<TurnDemand> demands) = 0;

  /// Checkpoints: writes the state this term carries from one substep to the next (integrating
  /// targets, a delay line), and reads it back into one set up the same way. Called between
  /// substeps only. Default: no state carried over; a term that keeps some must override both.
  virtual void saveState(StateWriter& out) const { (void)out; }
  /// See saveState(). Throws CheckpointError when what it reads does not fit (another bird count).
  virtual void loadState(StateReader& in) { (void)in; }
};

}  // namespace flock2
