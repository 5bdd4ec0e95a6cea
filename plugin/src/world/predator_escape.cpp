#include "flock2/world/predator_escape.hpp"

#include <btBulletCollisionCommon.h>
#include <cassert>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flock2/bullet/flock.hpp"
#include "flock2/social/social_terms.hpp"

namespace flock2 {

PredatorEscape::PredatorEscape(const Flock* predators, const PredatorEscapeParams& p,
                               const PeriodicBox& box)
    : predators_(predators), params_(p), box_(box) {
  if (!(p.detection_radius > 0))
    throw std::invalid_argument("escape detection_radius must be > 0 m");
  if (!(p.strength >= 0)) throw std::invalid_argument("escape strength must be >= 0");
  if (!(p.field_of_view >= 0 && p.field_of_view <= 2 * kPi + 1e-12)) {
    throw std::invalid_argument("escape fov must be in [0, 360] degrees");
  }
  positions_.reserve(predators_ ? predators_->size() : 0);
}

void PredatorEscape::addThreat(const btCollisionObject& body) {
  threats_.push_back(&body);
  positions_.reserve(threats_.size() + (predators_ ? predators_->size() : 0));
}

void PredatorEscape::resize(std::size_t birds) {
  reacting_.resize(birds, 0);
}

void PredatorEscape::addDemands(const SubstepView& view, std::span<TurnDemand> demands) {
  const FlockSnapshot& s = view.snapshot;
  const std::int64_t n = std::int64_t(s.size());
  assert(reacting_.size() == s.size() && "PredatorEscape::resize() was not called");
  // Every predator's position this substep (capacity reserved at set-up, unless predators were
  // added to their flock later).
  positions_.clear();
  if (predators_) {
    const FlockSnapshot& hunters = predators_->snapshot();
    positions_.insert(positions_.end(), hunters.position.begin(), hunters.position.end());
  }
  for (const btCollisionObject* body : threats_) {
    const btVector3& o = body->getWorldTransform().getOrigin();
    positions_.emplace_back(o.x(), o.y(), o.z());
  }
  const double D = params_.detection_radius;
  const double cos_half = std::cos(0.5 * params_.field_of_view);
  const bool all_round = params_.field_of_view >= 2 * kPi - 1e-9;

#pragma omp parallel for num_threads(view.threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    reacting_[i] = 0;
    const Vec3 forward = BodyFrame::of(s.orientation[i]).forward;
    double nearest = D;
    Vec3 away = Vec3::Zero();
    for (const Vec3& predator : positions_) {
      const Vec3 to_predator = box_.displacement(s.position[i], predator);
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
