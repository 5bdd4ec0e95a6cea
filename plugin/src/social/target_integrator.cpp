#include "flock2/social/target_integrator.hpp"

#include <algorithm>

namespace flock2 {

TurnDemand integrateTargets(TargetState& s, const BodyFrame& frame, const Vec3& motion,
                            const TurnDemand& increment, const TargetIntegratorParams& p,
                            double dt) {
  const double heading = headingOf(motion);
  if (std::isnan(s.heading)) s.heading = heading;
  const double scale = dt / p.target_step;
  // Without a heading leak or the saturating sum, exactly the author's sum (kept bit for bit).
  const double decay = p.heading_decay_time > 0 ? std::exp(-dt / p.heading_decay_time) : 1.0;
  const double lead = p.saturates() ? wrapAngle(s.heading - heading) * decay + scale * increment.yaw
                                    : wrapAngle(s.heading + scale * increment.yaw - heading);
  const double error = std::clamp(lead, -p.max_heading_error, p.max_heading_error);
  s.heading = wrapAngle(heading + error);
  s.pitch = std::clamp(s.pitch * std::exp(-dt / p.pitch_decay_time) + scale * increment.pitch,
                       p.pitch_min, p.pitch_max);
  // A right turn (heading toward +z) is a rotation about -y.
  TurnDemand d = demandFromRotation(frame, -error * kWorldUp);
  d.pitch += s.pitch;
  return d;
}

}  // namespace flock2
