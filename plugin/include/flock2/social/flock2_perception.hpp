#pragma once
// The Flock2 model's perception: neighbours -> social terms -> one turn demand per bird.

#include <cstdint>
#include <span>
#include <vector>

#include "flock2/neighbours/periodic_box.hpp"
#include "flock2/social/perception_interfaces.hpp"
#include "flock2/social/social_params.hpp"

namespace flock2 {

/// Sums, per bird, avoidance (nearest visible bird), alignment and cohesion (its k nearest
/// visible birds), the peripheral boundary term toward the flock centroid (or, with
/// BoundaryCentroid::kVisible, toward the centroid of the birds the bird sees), and the ground
/// and ceiling bands (docs/design.md, "Perception"). Needs the flock's neighbour search. The flock
/// centroid is the mean position of all birds, on wrapped axes the circular mean, recomputed
/// every substep.
/// With SocialParams::targets = kIntegrating the sum is an increment of each bird's targets
/// (integrateTargets), which this object keeps from substep to substep. With
/// SocialParams::perception_delay_steps = D > 0, computeTerms() returns the sums formed D
/// substeps earlier (zero for the first D substeps: nothing seen yet); terms a DemandChain adds
/// after it are not delayed. With an alignment lead or the turn commit
/// (SocialParams::tracksAlignment()) it keeps each bird's last bearing to its neighbours' mean
/// velocity (seen from the direction of motion with SocialParams::level_lead); with the commit
/// the increments' yaw is not wrapped and the heading target's sum saturates
/// (TargetIntegratorParams::saturating_sum, the default since stop 26). The constructor throws
/// std::invalid_argument for the commit with a wrapping sum (saturating_sum off and no heading
/// leak) or with level_lead.
class Flock2Perception final : public TurnDemandSource {
 public:
  Flock2Perception(const SocialParams& params, const PeriodicBox& box,
                   const AltitudeLimits& limits);

  void resize(std::size_t birds) override;
  void computeDemands(const SubstepView& view, std::span<TurnDemand> demands) override;
  /// The summed terms T of every bird, not yet wrapped (mapTerms() wraps them, after any terms
  /// a DemandChain adds).
  void computeTerms(const SubstepView& view, std::span<TurnDemand> terms) override;
  /// T (with any terms a DemandChain added) on the sphere (eq. 15: yaw wrapped into (-pi, pi],
  /// pitch held to +-90 degrees), once. Literal reading: that is the demand. Integrating: it is
  /// this substep's increment of the bird's targets, and the demand is the targets' offset.
  void mapTerms(const SubstepView& view, std::span<TurnDemand> terms) override;
  /// Checkpoints: the integrating targets, the perception delay line (its sums and the slot
  /// written next), the last alignment bearings (lead or commit) and the trimmed frame's
  /// low-passed angles of attack; what each substep recomputes (boundary flags, the centroid)
  /// is not kept.
  void saveState(StateWriter& out) const override;
  /// See saveState(); throws CheckpointError for another bird count or delay, or a checkpoint
  /// written with the alignment bearings kept (lead or commit) where they are not here, or the
  /// other way round.
  void loadState(StateReader& in) override;

  /// 1 for each bird the boundary term acted on in the last substep (n_i < B), else 0.
  std::span<const std::uint8_t> boundaryActive() const { return boundary_active_; }
  /// Per bird: the integrating reading's targets (empty with the literal reading).
  std::span<const TargetState> targets() const { return targets_; }
  /// The flock centroid C of the last substep [m].
  const Vec3& centroid() const { return centroid_; }
  const SocialParams& params() const { return params_; }

 private:
  // Replaces each bird's sum by the one it formed perception_delay_steps substeps ago.
  void delay(std::span<TurnDemand> terms);

  SocialParams params_;
  PeriodicBox box_;
  AltitudeLimits limits_;
  std::vector<std::uint8_t> boundary_active_;
  std::vector<TargetState> targets_;  // per bird, integrating reading only
  // The vision delay line: D substeps x birds sums, slot `delay_slot_` the oldest.
  std::vector<TurnDemand> delayed_;
  std::size_t delay_slot_ = 0;
  // Per bird, the bearing to the neighbours' mean velocity of the last substep [rad], in the
  // bearing frame or, with level_lead, from the direction of motion (lead or commit only); NaN
  // yaw when there was none.
  std::vector<TurnDemand> last_align_;
  // Per bird, the low-passed angle of attack [rad] the trimmed bearing frame pitches the body
  // axes down by (bearing_frame kTrimmed only); NaN until the bird's first substep.
  std::vector<double> trim_alpha_;
  Vec3 centroid_ = Vec3::Zero();
};

/// Centroid of `positions` [m]: the arithmetic mean, except along wrapped axes of `box`, where
/// it is the circular mean (the point whose periodic images are nearest on average). Summed in
/// index order, so it is the same on any thread count.
Vec3 flockCentroid(std::span<const Vec3> positions, const PeriodicBox& box);

}  // namespace flock2
