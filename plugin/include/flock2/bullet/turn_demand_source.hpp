#pragma once
// Where a flock's turn demands come from: the interface, and a heading-hold implementation.

#include <span>
#include <vector>

#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/flight/attitude_controller.hpp"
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
};

/// Computes every bird's social force for one substep, for force-based models (docs/design.md,
/// "The Reynolds baseline"). Same contract as TurnDemandSource: called once per substep from
/// the pre-tick callback after gather and neighbours, writes forces[i] [N] for every bird from
/// the view alone, never calls into Bullet.
class SocialForceSource {
 public:
  virtual ~SocialForceSource() = default;
  /// Fills `forces` (one per bird, same order as the snapshot) [N].
  virtual void computeForces(const SubstepView& view, std::span<Vec3> forces) = 0;
};

/// Steers each bird toward a target heading in the horizontal plane: the demand is `gain` times
/// the rotation about the vertical from the heading of its motion to the target, the heading
/// error wrapped into (-pi, pi] (so a 180 degree demand turns right, level). A bird settles on
/// its heading with time constant k_r / gain where its lift allows. Used by the demo's scripted
/// turns and the flight tests.
class HeadingHold final : public TurnDemandSource {
 public:
  /// `gain` is dimensionless; 1 makes the demanded turn rate error / k_r.
  explicit HeadingHold(double gain = 1.0) : gain_(gain) {}

  /// Sets bird `bird`'s target heading [rad] (0 along +x, positive toward +z). Birds without a
  /// target keep the heading they had when first seen.
  void setTarget(std::size_t bird, double heading);
  /// The target heading of `bird` [rad], or NaN before it is set or first seen.
  double target(std::size_t bird) const;

  void computeDemands(const SubstepView& view, std::span<TurnDemand> demands) override;

 private:
  double gain_;
  std::vector<double> targets_;  // NaN = not set yet
};

}  // namespace flock2
