#include "flock2/world/hunter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "flock2/bullet/flock.hpp"
#include "flock2/social/flock2_perception.hpp"

namespace flock2 {

FlightParams falconFlightParams() {
  FlightParams f = appendixAFlightParams();  // k_r 250 ms, no speed hold: the falcon's pace
  f.mass = 0.8;                              // kg
  f.wing_span = 1.0;                         // m
  f.wing_area = 0.12;                        // m^2
  f.lift_coefficient_trim = 2.0 * f.mass * f.gravity / (f.air_density * 15.0 * 15.0 * f.wing_area);
  f.drag_coefficient_trim = f.lift_coefficient_trim / 8.0;                               // L/D 8
  f.thrust = 0.5 * f.air_density * 15.0 * 15.0 * f.wing_area * f.drag_coefficient_trim;  // N
  f.min_speed = 8.0;                                                                     // m/s
  f.max_speed = 30.0;                                                                    // m/s
  const double scale = (0.8 * 1.0 * 1.0) / (0.08 * 0.38 * 0.38);  // m b^2 ratio to the starling
  f.inertia = {1.5e-4 * scale, 2.8e-4 * scale, 1.5e-4 * scale};   // kg m^2
  return f;
}

const char* huntStateName(HuntState state) {
  switch (state) {
    case HuntState::kCruise:
      return "cruise";
    case HuntState::kChase:
      return "chase";
    case HuntState::kStrike:
      return "strike";
    case HuntState::kRecover:
      return "recover";
  }
  return "?";
}

Hunter::Hunter(const Flock& prey, const HuntParams& p, const PeriodicBox& box)
    : prey_(prey), params_(p), box_(box) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(p.cruise_radius) || !positive(p.strike_distance) || !positive(p.catch_radius) ||
      !positive(p.chase_gain) || !positive(p.strike_gain) || !(p.cruise_time >= 0) ||
      !(p.chase_time > 0) || !(p.strike_time > 0) || !(p.recover_time >= 0) ||
      !(p.lead_time >= 0) || !std::isfinite(p.cruise_height)) {
    throw std::invalid_argument(
        "hunt: radii, distances, gains and chase/strike times must be > 0, "
        "cruise/recover/lead times >= 0");
  }
  if (p.catch_radius >= p.strike_distance) {
    throw std::invalid_argument("hunt: catch_radius must be smaller than strike_distance");
  }
  catches_.reserve(4096);
}

void Hunter::enter(Predator& p, HuntState state, double time) {
  p.state = state;
  p.since = time;
}

std::size_t Hunter::selectTarget(const Vec3& position) const {
  const FlockSnapshot& s = prey_.snapshot();
  const Neighbourhood& nb = prey_.neighbourhood();
  const Vec3 centroid = flockCentroid(s.position, box_);
  std::size_t best = 0;
  double best_score = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double to_predator = box_.displacement(position, s.position[i]).norm();
    double score = -to_predator;  // kNearest
    if (params_.target == TargetRule::kPeripheral) {
      score = box_.displacement(centroid, s.position[i]).norm();
    } else if (params_.target == TargetRule::kIsolated) {
      const bool alone = nb.size() != s.size() || nb.count[i] == 0;
      score =
          alone
              ? 1e9 - to_predator
              : box_.displacement(s.position[i], s.position[std::size_t(nb.nearest[i][0])]).norm();
    }
    if (score > best_score) best_score = score, best = i;  // ties: the lowest index
  }
  return best;
}

namespace {

// The demand turning `motion` toward `desired` (both unit), `gain` per radian of error.
TurnDemand steer(const BodyFrame& frame, const Vec3& motion, const Vec3& desired, double gain) {
  const double c = std::clamp(motion.dot(desired), -1.0, 1.0);
  Vec3 axis = motion.cross(desired);
  if (axis.squaredNorm() < 1e-18)
    axis = c > 0 ? Vec3::Zero() : kWorldUp;  // straight or behind
  else
    axis.normalize();
  const TurnDemand d = demandFromRotation(frame, axis * std::acos(c));
  return {gain * d.yaw, gain * d.pitch};
}

}  // namespace

void Hunter::resize(std::size_t predators) {
  predators_.resize(predators);
}

void Hunter::computeDemands(const SubstepView& view, std::span<TurnDemand> demands) {
  const FlockSnapshot& s = view.snapshot;
  const FlockSnapshot& prey = prey_.snapshot();
  assert(predators_.size() == s.size() && "Hunter::resize() was not called");
  const HuntParams& hp = params_;
  const double t = view.time;
  bool centroid_ready = false;
  Vec3 centroid = Vec3::Zero();
  for (std::size_t k = 0; k < s.size(); ++k) {
    Predator& p = predators_[k];
    const Vec3& pos = s.position[k];
    const BodyFrame frame = BodyFrame::of(s.orientation[k]);
    const double speed = s.velocity[k].norm();
    const Vec3 motion = motionDirection(s.velocity[k], frame);
    p.nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < prey.size(); ++i) {
      p.nearest = std::min(p.nearest, box_.displacement(pos, prey.position[i]).norm());
    }
    if (prey.size() == 0) {
      demands[k] = {};
      continue;
    }
    // State transitions first, then the steering of the state it is in.
    double to_target = std::numeric_limits<double>::infinity();
    Vec3 target_offset = Vec3::Zero();
    auto measureTarget = [&] {
      target_offset = box_.displacement(pos, prey.position[p.target]);
      to_target = target_offset.norm();
    };
    switch (p.state) {
      case HuntState::kCruise:
        if (t - p.since >= hp.cruise_time) {
          p.target = selectTarget(pos);
          enter(p, HuntState::kChase, t);
        }
        break;
      case HuntState::kChase:
        measureTarget();
        if (to_target < hp.strike_distance) {
          ++strikes_;
          enter(p, HuntState::kStrike, t);
        } else if (t - p.since >= hp.chase_time) {
          enter(p, HuntState::kRecover, t);
        }
        break;
      case HuntState::kStrike:
        measureTarget();
        if (to_target < hp.catch_radius) {
          catches_.push_back({t, k, p.target});
          enter(p, HuntState::kRecover, t);
        } else if (t - p.since >= hp.strike_time || to_target > 2 * hp.strike_distance) {
          ++misses_;
          enter(p, HuntState::kRecover, t);
        }
        break;
      case HuntState::kRecover:
        if (t - p.since >= hp.recover_time) enter(p, HuntState::kCruise, t);
        break;
    }
    Vec3 desired = motion;
    double gain = 1.0;
    switch (p.state) {
      case HuntState::kCruise: {
        if (!centroid_ready) centroid = flockCentroid(prey.position, box_), centroid_ready = true;
        const Vec3 to = box_.displacement(pos, centroid + Vec3(0.0, hp.cruise_height, 0.0));
        Vec3 inward(to.x(), 0.0, to.z());
        const double dist = inward.norm();
        Vec3 horizontal = Vec3(motion.x(), 0.0, motion.z());
        if (dist > 1e-6) {
          inward /= dist;
          const Vec3 tangent = inward.cross(kWorldUp);  // circle counter-clockwise seen from above
          horizontal = tangent +
                       inward * std::clamp((dist - hp.cruise_radius) / hp.cruise_radius, -1.0, 1.0);
        }
        if (horizontal.squaredNorm() < 1e-12) horizontal = Vec3(1.0, 0.0, 0.0);
        desired = (horizontal.normalized() + kWorldUp * std::clamp(to.y() / 20.0, -0.4, 0.4))
                      .normalized();
        break;
      }
      case HuntState::kChase:
      case HuntState::kStrike: {
        measureTarget();
        const double lead = std::min(hp.lead_time, to_target / std::max(speed, 1.0));
        const Vec3 aim = target_offset + lead * prey.velocity[p.target];
        if (aim.squaredNorm() > 1e-12) desired = aim.normalized();
        gain = p.state == HuntState::kChase ? hp.chase_gain : hp.strike_gain;
        break;
      }
      case HuntState::kRecover: {
        Vec3 horizontal(motion.x(), 0.0, motion.z());
        if (horizontal.squaredNorm() < 1e-12)
          horizontal = Vec3(frame.forward.x(), 0.0, frame.forward.z());
        if (horizontal.squaredNorm() < 1e-12) horizontal = Vec3(1.0, 0.0, 0.0);
        desired = (horizontal.normalized() + 0.35 * kWorldUp).normalized();  // climb at ~20 deg
        break;
      }
    }
    demands[k] = steer(frame, motion, desired, gain);
  }
}

void Hunter::saveState(StateWriter& out) const {
  out.section("HUNT");
  out.putVector(predators_);
  out.putVector(catches_);
  out.put(std::int64_t(strikes_));
  out.put(std::int64_t(misses_));
}

void Hunter::loadState(StateReader& in) {
  in.section("HUNT");
  in.getVector(predators_);
  in.getVector(catches_);
  strikes_ = long(in.get<std::int64_t>());
  misses_ = long(in.get<std::int64_t>());
}

}  // namespace flock2
