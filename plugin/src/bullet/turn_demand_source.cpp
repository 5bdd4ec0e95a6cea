#include "flock2/bullet/turn_demand_source.hpp"

#include <cassert>
#include <cmath>
#include <limits>

namespace flock2 {

void HeadingHold::setTarget(std::size_t bird, double heading) {
  if (bird >= targets_.size()) targets_.resize(bird + 1, std::numeric_limits<double>::quiet_NaN());
  targets_[bird] = heading;
}

double HeadingHold::target(std::size_t bird) const {
  return bird < targets_.size() ? targets_[bird] : std::numeric_limits<double>::quiet_NaN();
}

void HeadingHold::resize(std::size_t birds) {
  if (targets_.size() < birds) targets_.resize(birds, std::numeric_limits<double>::quiet_NaN());
}

void HeadingHold::computeDemands(const SubstepView& view, std::span<TurnDemand> demands) {
  const FlockSnapshot& s = view.snapshot;
  assert(targets_.size() >= s.size() && "HeadingHold::resize() was not called for every bird");
  for (std::size_t i = 0; i < s.size(); ++i) {
    const BodyFrame frame = BodyFrame::of(s.orientation[i]);
    const Vec3 motion = motionDirection(s.velocity[i], frame);
    if (std::isnan(targets_[i])) targets_[i] = headingOf(motion);
    // A right turn (heading toward +z) is a rotation about -y.
    const double error = wrapAngle(targets_[i] - headingOf(motion));
    demands[i] = demandFromRotation(frame, -gain_ * error * kWorldUp);
  }
}

}  // namespace flock2
