#include "flock2/world/predator_escape.hpp"

#include <cmath>
#include <stdexcept>

#include "flock2/bullet/flock.hpp"
#include "flock2/social/social_terms.hpp"

namespace flock2 {

PredatorEscape::PredatorEscape(const Flock& predators, const PredatorEscapeParams& p,
                               const PeriodicBox& box)
    : predators_(predators), params_(p), box_(box) {
  if (!(p.detection_radius > 0))
    throw std::invalid_argument("escape detection_radius must be > 0 m");
  if (!(p.strength >= 0)) throw std::invalid_argument("escape strength must be >= 0");
  if (!(p.field_of_view >= 0 && p.field_of_view <= 2 * 3.141592653589793 + 1e-12)) {
    throw std::invalid_argument("escape fov must be in [0, 360] degrees");
  }
}

void PredatorEscape::addDemands(const SubstepView& view, std::span<TurnDemand> demands) {
  const FlockSnapshot& s = view.snapshot;
  const FlockSnapshot& hunters = predators_.snapshot();
  const std::int64_t n = std::int64_t(s.size());
  if (reacting_.size() != s.size()) reacting_.assign(s.size(), 0);  // set-up
  const double D = params_.detection_radius;
  const double cos_half = std::cos(0.5 * params_.field_of_view);
  const bool all_round = params_.field_of_view >= 2 * 3.141592653589793 - 1e-9;

#pragma omp parallel for num_threads(view.threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    reacting_[i] = 0;
    const Vec3 forward = BodyFrame::of(s.orientation[i]).forward;
    double nearest = D;
    Vec3 away = Vec3::Zero();
    for (std::size_t k = 0; k < hunters.size(); ++k) {
      const Vec3 to_predator = box_.displacement(s.position[i], hunters.position[k]);
      const double d = to_predator.norm();
      if (!(d < nearest)) continue;
      if (!all_round && forward.dot(to_predator) < cos_half * d) continue;  // not in view
      nearest = d;
      away = -to_predator;
    }
    if (nearest >= D) continue;
    reacting_[i] = 1;
    const double weight = params_.strength * (1.0 - nearest / D);
    const TurnDemand t = seenFrom(s.orientation[i], away);
    demands[i].yaw += weight * t.yaw;
    demands[i].pitch += weight * t.pitch;
  }
}

}  // namespace flock2
