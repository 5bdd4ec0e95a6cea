#pragma once
// A heading-hold turn-demand source (the demo's scripted turns, the flight tests). The
// interfaces it implements are in flock2/social/perception_interfaces.hpp.

#include <span>
#include <vector>

#include "flock2/social/perception_interfaces.hpp"

namespace flock2 {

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

  void resize(std::size_t birds) override;
  void computeDemands(const SubstepView& view, std::span<TurnDemand> demands) override;

 private:
  double gain_;
  std::vector<double> targets_;  // NaN = not set yet
};

}  // namespace flock2
