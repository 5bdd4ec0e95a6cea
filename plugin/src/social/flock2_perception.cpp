#include "flock2/social/flock2_perception.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "flock2/flight/flight_model.hpp"
#include "flock2/social/social_terms.hpp"

namespace flock2 {
namespace {

// A bird's last alignment bearing when it had no neighbours (so no lead on the next one).
constexpr TurnDemand kNoAlignment{std::numeric_limits<double>::quiet_NaN(), 0.0};

// The alignment term k * bearing plus its lead, lead_steps = tau_a / dt times the change of the
// tracked bearing since the last substep. The tracked bearing is `bearing` itself, or `level`
// where given (SocialParams::level_lead: the same neighbours seen from the direction of motion).
// Its yaw is an angle in (-pi, pi] (with the commit, unwrapped against `last` up to +-3 pi / 2),
// and the change is wrapped there (the neighbours' heading passing behind the bird is no
// change), then scaled by k; `last` becomes the tracked bearing.
TurnDemand alignmentWithLead(TurnDemand bearing, const TurnDemand* level, TurnDemand& last,
                             double k, double lead_steps, bool commit) {
  assert(!(commit && level) && "the turn commit tracks the term's own bearing");
  const bool seen = !std::isnan(last.yaw);
  // The turn commit: unwrap the yaw against the last one while that lay behind the bird.
  if (commit && seen && std::abs(last.yaw) > 0.5 * kPi) {
    bearing.yaw = last.yaw + wrapAngle(bearing.yaw - last.yaw);
    if (std::abs(bearing.yaw) > 1.5 * kPi) bearing.yaw = wrapAngle(bearing.yaw);
  }
  const TurnDemand tracked = level ? *level : bearing;
  TurnDemand t{k * bearing.yaw, k * bearing.pitch};
  if (seen && lead_steps > 0) {
    t.yaw += lead_steps * k * wrapAngle(tracked.yaw - last.yaw);
    t.pitch += lead_steps * k * (tracked.pitch - last.pitch);
  }
  last = tracked;
  return t;
}

// The head frame's forward axis: the body's heading about the vertical, pitched to the
// flight-path angle of `motion` (unit). The body's forward when it points straight up or down.
Vec3 headForward(const Vec3& body_forward, const Vec3& motion) {
  Vec3 heading(body_forward.x(), 0.0, body_forward.z());
  const double n = heading.norm();
  if (!(n > 1e-9)) return body_forward;
  const double climb = std::clamp(motion.y(), -1.0, 1.0);
  return std::sqrt(1.0 - climb * climb) * heading / n + climb * kWorldUp;
}

// The orientation a bird's bearings are measured in (SocialParams::bearing_frame), from its body
// orientation `body` (whose axes are `frame`), its unit direction of motion and, for kTrimmed,
// its low-passed angle of attack `trim` [rad].
Quat bearingOrientation(BearingFrame bearing_frame, const Quat& body, const BodyFrame& frame,
                        const Vec3& motion, double trim) {
  switch (bearing_frame) {
    case BearingFrame::kBody:
      return body;
    case BearingFrame::kMotion:
      return levelOrientationOr(motion, body);
    case BearingFrame::kFlow:
      return Quat(Quat::FromTwoVectors(frame.forward, motion) * body);
    case BearingFrame::kTrimmed:
      return Quat(Eigen::AngleAxisd(-trim, frame.side) * body);
    case BearingFrame::kHead:
      return levelOrientationOr(headForward(frame.forward, motion), body);
  }
  assert(false && "bearingOrientation: unknown bearing frame");
  return body;
}

}  // namespace

Flock2Perception::Flock2Perception(const SocialParams& params, const PeriodicBox& box,
                                   const AltitudeLimits& limits)
    : params_(params), box_(box), limits_(limits) {
  // The turn commit's bearings may pass +-pi; the author's wrapped target sum would undo that.
  if (params_.align_turn_commit && !params_.integrator.saturates()) {
    throw std::invalid_argument(
        "social parameters: align_turn_commit needs integrator.saturating_sum = true (the scene "
        "key social.saturating_target)");
  }
  if (params_.align_turn_commit && params_.level_lead) {
    throw std::invalid_argument(
        "social parameters: align_turn_commit and level_lead cannot be combined (the commit "
        "tracks the term's own bearing)");
  }
}

Vec3 flockCentroid(std::span<const Vec3> positions, const PeriodicBox& box) {
  if (positions.empty()) return Vec3::Zero();
  const double two_pi = 2.0 * kPi;
  Vec3 sum = Vec3::Zero();
  double cx = 0, sx = 0, cz = 0, sz = 0;
  for (const Vec3& p : positions) {
    sum += p;
    if (box.wrap_x) {
      const double a = two_pi * (p.x() - box.min.x()) / box.lengthX();
      cx += std::cos(a), sx += std::sin(a);
    }
    if (box.wrap_z) {
      const double a = two_pi * (p.z() - box.min.z()) / box.lengthZ();
      cz += std::cos(a), sz += std::sin(a);
    }
  }
  Vec3 c = sum / double(positions.size());
  auto circular = [&](double cs, double sn, double lo, double len) {
    double a = std::atan2(sn, cs);
    if (a < 0) a += two_pi;
    return lo + len * a / two_pi;
  };
  if (box.wrap_x) c.x() = circular(cx, sx, box.min.x(), box.lengthX());
  if (box.wrap_z) c.z() = circular(cz, sz, box.min.z(), box.lengthZ());
  return c;
}

void Flock2Perception::saveState(StateWriter& out) const {
  out.section("F2PC");
  out.putVector(targets_);
  out.putVector(delayed_);
  out.put(std::uint64_t(delay_slot_));
  out.putVector(last_align_);
  out.putVector(trim_alpha_);
}

void Flock2Perception::loadState(StateReader& in) {
  in.section("F2PC");
  in.getVector(targets_, targets_.size());
  in.getVector(delayed_, delayed_.size());
  delay_slot_ = std::size_t(in.get<std::uint64_t>());
  if (delay_slot_ >= std::size_t(std::max(1, params_.perception_delay_steps))) {
    throw CheckpointError(in.what() + ": corrupt checkpoint: perception delay slot " +
                          std::to_string(delay_slot_) + " of " +
                          std::to_string(params_.perception_delay_steps));
  }
  in.getVector(last_align_, last_align_.size());
  in.getVector(trim_alpha_, trim_alpha_.size());
}

void Flock2Perception::resize(std::size_t birds) {
  boundary_active_.resize(birds, 0);
  if (params_.targets == TargetReading::kIntegrating) targets_.resize(birds, TargetState{});
  if (params_.tracksAlignment()) last_align_.resize(birds, kNoAlignment);
  if (params_.bearing_frame == BearingFrame::kTrimmed) {
    trim_alpha_.resize(birds, std::numeric_limits<double>::quiet_NaN());
  }
  // A bird added later has seen nothing yet: its delayed sums are zero.
  const std::size_t old_birds = params_.perception_delay_steps > 0
                                    ? delayed_.size() / std::size_t(params_.perception_delay_steps)
                                    : 0;
  if (params_.perception_delay_steps > 0 && birds != old_birds) {
    std::vector<TurnDemand> grown(std::size_t(params_.perception_delay_steps) * birds);
    for (std::size_t d = 0; d < std::size_t(params_.perception_delay_steps); ++d) {
      for (std::size_t i = 0; i < std::min(birds, old_birds); ++i) {
        grown[d * birds + i] = delayed_[d * old_birds + i];
      }
    }
    delayed_ = std::move(grown);
  }
}

void Flock2Perception::delay(std::span<TurnDemand> terms) {
  const std::size_t n = terms.size();
  assert(delayed_.size() == std::size_t(params_.perception_delay_steps) * n &&
         "Flock2Perception::resize() was not called");
  // Swap this substep's sums with the oldest in the line, then advance the line.
  TurnDemand* slot = delayed_.data() + delay_slot_ * n;
  for (std::size_t i = 0; i < n; ++i) std::swap(terms[i], slot[i]);
  delay_slot_ = (delay_slot_ + 1) % std::size_t(params_.perception_delay_steps);
}

void Flock2Perception::computeDemands(const SubstepView& view, std::span<TurnDemand> demands) {
  computeTerms(view, demands);
  mapTerms(view, demands);
}

void Flock2Perception::mapTerms(const SubstepView& view, std::span<TurnDemand> terms) {
  const FlockSnapshot& s = view.snapshot;
  const std::int64_t n = std::int64_t(s.size());
  // Eq. 15's wrap, once, after every term (the social ones and any a DemandChain added).
  if (params_.targets != TargetReading::kIntegrating) {
    for (std::int64_t i = 0; i < n; ++i) terms[i] = onSphere(terms[i]);
    return;
  }
  assert(targets_.size() == s.size() && "Flock2Perception::resize() was not called");
  // With the turn commit the increment's yaw is not wrapped: it may pass +-pi on purpose.
  const bool wrap_yaw = !params_.align_turn_commit;
#pragma omp parallel for num_threads(view.threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const BodyFrame frame = BodyFrame::of(s.orientation[i]);
    const Vec3 motion = motionDirection(s.velocity[i], frame);
    terms[i] = integrateTargets(targets_[std::size_t(i)], frame, motion,
                                onSphere(terms[i], wrap_yaw), params_.integrator, view.dt);
  }
}

void Flock2Perception::computeTerms(const SubstepView& view, std::span<TurnDemand> demands) {
  assert(view.neighbours && "Flock2Perception needs the flock's neighbour search");
  const FlockSnapshot& s = view.snapshot;
  const Neighbourhood& nb = *view.neighbours;
  const std::int64_t n = std::int64_t(s.size());
  assert(boundary_active_.size() == s.size() && "Flock2Perception::resize() was not called");
  centroid_ = flockCentroid(s.position, box_);
  const SocialParams& p = params_;
  // The unit vectors to the neighbours cost a square root each; only the centrality weight uses
  // them.
  const bool centrality_used = p.boundary_weight == BoundaryWeight::kCentrality;
  const double view_cos = std::cos(0.5 * p.field_of_view);
  const bool lead = p.tracksAlignment();
  const double lead_steps = p.leadsAlignment() ? p.align_lead_time / view.dt : 0.0;
  assert((!lead || last_align_.size() == s.size()) && "Flock2Perception::resize() was not called");
  const bool trimmed = p.bearing_frame == BearingFrame::kTrimmed;
  assert((!trimmed || trim_alpha_.size() == s.size()) &&
         "Flock2Perception::resize() was not called");
  // The share of the gap the trim's low-pass closes per substep.
  const double trim_gain = trimmed ? -std::expm1(-view.dt / p.trim_time) : 0.0;

#pragma omp parallel for num_threads(view.threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3& pos = s.position[i];
    const BodyFrame frame = BodyFrame::of(s.orientation[i]);
    const Vec3 motion = motionDirection(s.velocity[i], frame);
    // The trimmed frame's low-passed angle of attack, from the bird's first substep on (the
    // angle to the direction of motion over the ground: the angle of attack without wind).
    double trim = 0.0;
    if (trimmed) {
      double& a = trim_alpha_[std::size_t(i)];
      const double alpha = angleOfAttack(frame, motion);
      a = std::isnan(a) ? alpha : a + trim_gain * wrapAngle(alpha - a);
      trim = a;
    }
    const Quat q = bearingOrientation(p.bearing_frame, s.orientation[i], frame, motion, trim);
    TurnDemand sum;
    auto add = [&sum](const TurnDemand& t) {
      sum.yaw += t.yaw;
      sum.pitch += t.pitch;
    };
    const int k = nb.count[i];
    if (lead && k == 0) last_align_[std::size_t(i)] = kNoAlignment;
    Vec3 unit_sum = Vec3::Zero();       // of the unit vectors to the k nearest (centrality)
    Vec3 to_neighbours = Vec3::Zero();  // mean offset to the k nearest
    if (k > 0) {
      const auto& list = nb.nearest[i];
      const Vec3 to_nearest = box_.displacement(pos, s.position[list[0]]);
      if (!(p.avoid_radius > 0) || to_nearest.squaredNorm() < p.avoid_radius * p.avoid_radius) {
        add(avoidanceTerm(q, to_nearest, p.avoid, p.avoid_floor, p.avoid_falloff));
      }
      Vec3 mean_velocity = Vec3::Zero(), mean_offset = Vec3::Zero();
      for (int m = 0; m < k; ++m) {
        mean_velocity += s.velocity[list[m]];
        const Vec3 offset = box_.displacement(pos, s.position[list[m]]);
        mean_offset += offset;
        if (centrality_used) {
          const double d = offset.norm();
          if (d > 0) unit_sum += offset / d;
        }
      }
      if (lead) {
        const Vec3 mean = mean_velocity / k;
        TurnDemand level;
        // Under bearing_frame "motion" q is already the level frame.
        if (p.level_lead) {
          level = p.bearing_frame == BearingFrame::kMotion
                      ? seenFrom(q, mean)
                      : seenFrom(levelOrientationOr(motion, s.orientation[i]), mean);
        }
        add(alignmentWithLead(seenFrom(q, mean), p.level_lead ? &level : nullptr,
                              last_align_[std::size_t(i)], p.align, lead_steps,
                              p.align_turn_commit));
      } else {
        add(alignmentTerm(q, mean_velocity / k, p.align));
      }
      to_neighbours = mean_offset / k;
      add(cohesionTerm(q, to_neighbours, p.cohesion));
    }
    const int visible = nb.visible[i];
    const Vec3 to_centre = p.boundary_centroid == BoundaryCentroid::kVisible ? nb.visible_offset[i]
                           : p.boundary_centroid == BoundaryCentroid::kNeighbours
                               ? to_neighbours
                               : box_.displacement(pos, centroid_);
    double weight = 0.0;
    if (p.boundary_weight == BoundaryWeight::kCentrality) {
      weight = centralityBoundaryWeight(centrality(unit_sum, k), p.boundary, p.centrality_floor);
      boundary_active_[i] = weight >= 0.5 * p.boundary && p.boundary > 0 ? 1 : 0;  // C >= 0.71
    } else {
      weight = boundaryWeight(visible, p.boundary_size, p.boundary);
      boundary_active_[i] = weight > 0 ? 1 : 0;
    }
    if (p.boundary_in_view && weight > 0 &&
        frame.forward.dot(to_centre) < view_cos * to_centre.norm()) {
      weight = 0.0;  // the centre is in the blind rear cone
      boundary_active_[i] = 0;
    }
    add(boundaryTermAt(q, to_centre, weight));
    add(altitudeTerm(frame, motion, pos.y() - limits_.ground, limits_.ceiling - pos.y(),
                     p.ground_band, p.ground_strength, p.ceiling_band, p.ceiling_strength));
    demands[i] = sum;  // wrapped onto the sphere in mapTerms(), after any chained terms
  }
  if (p.perception_delay_steps > 0) delay(demands);
}

}  // namespace flock2
