#pragma once
// Prey reaction to predators: a perception term of the paper's form, away from a predator.

#include <cstdint>
#include <span>
#include <vector>

#include "flock2/neighbours/periodic_box.hpp"
#include "flock2/social/perception_interfaces.hpp"

class btCollisionObject;

namespace flock2 {

class Flock;

/// Parameters of the escape term. Ours: the paper names predators as future work (section 5).
struct PredatorEscapeParams {
  /// Detection radius D [m]: a bird reacts to a predator closer than this. Ours: 30 m, three
  /// times the visual radius R of the social terms (a falcon is larger and looked out for).
  double detection_radius = 30.0;
  /// Full cone in which a bird sees a predator [rad]. Ours: 360 degrees, because escape in
  /// starlings is also triggered by neighbours' reactions and by sound; set 290 degrees to use
  /// the social field of view (Appendix A).
  double field_of_view = 2.0 * kPi;
  /// k_escape (dimensionless): the demand is k (1 - d/D) times the yaw and pitch [rad] of the
  /// direction away from the nearest predator in view.
  double strength = 1.0;
};

/// Adds, for each bird with a predator in view within D, k (1 - d/D) times the yaw and pitch
/// of the direction away from the nearest such predator (periodic displacement). Predators are
/// the birds of a predator Flock (read from its snapshot: of the same substep when the prey flock
/// was constructed first, else one substep old) and any bodies of the caller's own (a drone, a
/// vehicle, a predator flown by other code), read from their world transforms each substep.
class PredatorEscape final : public TurnDemandTerm {
 public:
  /// `predators` (not owned, may be null) must outlive the term. Throws std::invalid_argument for
  /// D <= 0, strength < 0 or a field of view outside [0, 360] degrees.
  PredatorEscape(const Flock* predators, const PredatorEscapeParams& params,
                 const PeriodicBox& box);

  /// Makes a caller's own body a threat the birds escape from (not owned; it must stay alive
  /// while the term is used; it is only read). Set-up only.
  void addThreat(const btCollisionObject& body);

  void resize(std::size_t birds) override;
  void addDemands(const SubstepView& view, std::span<TurnDemand> demands) override;

  /// 1 for each bird that reacted to a predator in the last substep, else 0.
  std::span<const std::uint8_t> reacting() const { return reacting_; }
  const PredatorEscapeParams& params() const { return params_; }

 private:
  const Flock* predators_;
  std::vector<const btCollisionObject*> threats_;
  std::vector<Vec3> positions_;  // every predator's position this substep
  PredatorEscapeParams params_;
  PeriodicBox box_;
  std::vector<std::uint8_t> reacting_;
};

}  // namespace flock2
