#pragma once
// Predators: falcon flight parameters and the hunting behaviour that flies them.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "flock2/flight/flight_params.hpp"
#include "flock2/neighbours/periodic_box.hpp"
#include "flock2/social/perception_interfaces.hpp"

namespace flock2 {

class Flock;

/// A peregrine falcon (Falco peregrinus) for the flight model. Sources: mass 0.8 kg, between
/// males (about 0.6 kg) and females (about 0.95 kg), and span 1.0 m (0.95-1.15 m), Handbook of
/// the Birds of the World figures; wing area 0.12 m^2 (aspect ratio 8.3), Pennycuick, Bird
/// Flight Performance (1989) table for falcons. Ours: trim at 15 m/s (C_L 0.474 carries
/// 0.8 kg there), lift-to-drag 8 (C_D 0.0593), thrust equal to the trim drag (0.981 N), speed
/// band [8, 30] m/s, inertia scaled from the starling's by m b^2 (x69).
FlightParams falconFlightParams();

/// How a predator picks its target when a chase starts.
enum class TargetRule {
  kNearest,     ///< the prey bird nearest to the predator
  kPeripheral,  ///< the prey bird farthest from the prey flock's centroid
  kIsolated,    ///< the prey bird with the largest distance to its nearest neighbour
};

/// Parameters of the hunting behaviour. Ours, from descriptions of peregrine attacks on
/// starling flocks: they wait above the flock, dive at one bird, and often miss.
struct HuntParams {
  TargetRule target = TargetRule::kNearest;
  double cruise_height = 20.0;   ///< cruise this far above the prey centroid [m]
  double cruise_radius = 40.0;   ///< horizontal radius of the cruising circle [m]
  double cruise_time = 5.0;      ///< cruise this long before each chase [s]
  double chase_time = 20.0;      ///< give a chase up after this long [s]
  double strike_distance = 5.0;  ///< a chase becomes a strike closer than this [m]
  double strike_time = 2.0;      ///< a strike that has not caught after this long misses [s]
  /// A strike catches its target closer than this [m]. Ours: half the falcon's span, the reach
  /// of its legs and wings about its centre.
  double catch_radius = 0.5;
  double recover_time = 5.0;  ///< climb away this long after a catch or miss [s]
  double chase_gain = 2.0;    ///< turn demand per radian of aim error while chasing
  double strike_gain = 4.0;   ///< the same while striking
  double lead_time = 1.0;     ///< aim at most this far ahead of the target's motion [s]
};

/// The documented states of a predator, in the order they cycle.
enum class HuntState : std::uint8_t {
  kCruise,   ///< circle above the flock; after cruise_time select a target -> kChase
  kChase,    ///< pursue the target with lead; closer than strike_distance -> kStrike;
             ///< after chase_time -> kRecover
  kStrike,   ///< the final attack at strike_gain; within catch_radius: a catch -> kRecover;
             ///< after strike_time or beyond 2 strike_distance: a miss -> kRecover
  kRecover,  ///< climb away; after recover_time -> kCruise
};

/// Name of a state ("cruise", "chase", "strike", "recover").
const char* huntStateName(HuntState state);

/// One catch.
struct Catch {
  double time = 0;  ///< [s]
  std::size_t predator = 0;
  std::size_t bird = 0;  ///< index in the prey flock
};

/// Flies a flock of predators (a Flock with falconFlightParams) against a prey Flock: one state
/// machine per predator. A caught bird is counted, not removed: it flies on, and catches per
/// minute are rates against an undiminished flock.
///
/// Contract: a TurnDemandSource of the predators' Flock (see its contract); it reads the prey
/// flock's snapshot and neighbourhood of the same substep when the prey flock was constructed
/// first (else one substep old). Target selection and catch checks use periodic distances.
class Hunter final : public TurnDemandSource {
 public:
  /// `prey` (not owned) must outlive the hunter. Throws std::invalid_argument for impossible
  /// parameters.
  Hunter(const Flock& prey, const HuntParams& params, const PeriodicBox& box);

  void resize(std::size_t predators) override;
  void computeDemands(const SubstepView& view, std::span<TurnDemand> demands) override;
  /// Checkpoints: every predator's state machine (state, when it began, target, nearest prey),
  /// the catches so far and the strike and miss counts.
  void saveState(StateWriter& out) const override;
  /// See saveState().
  void loadState(StateReader& in) override;

  /// State of a predator (kCruise before the first substep).
  HuntState state(std::size_t predator) const { return at(predator).state; }
  /// Current target of a predator (meaningful in kChase and kStrike).
  std::size_t target(std::size_t predator) const { return at(predator).target; }
  /// Distance [m] from each predator to its nearest prey bird in the last substep (infinite
  /// before the first).
  double nearestPreyDistance(std::size_t predator) const { return at(predator).nearest; }
  /// Every catch so far, in time order.
  std::span<const Catch> catches() const { return catches_; }
  long strikes() const { return strikes_; }  ///< strikes begun so far
  long misses() const { return misses_; }    ///< strikes that did not catch
  const HuntParams& params() const { return params_; }

 private:
  struct Predator {
    HuntState state = HuntState::kCruise;
    double since = 0;  // time the state began [s]
    std::size_t target = 0;
    double nearest = std::numeric_limits<double>::infinity();
  };
  const Predator& at(std::size_t k) const {
    static const Predator before_first_substep;
    return k < predators_.size() ? predators_[k] : before_first_substep;
  }
  std::size_t selectTarget(const Vec3& position) const;
  void enter(Predator& p, HuntState state, double time);

  const Flock& prey_;
  HuntParams params_;
  PeriodicBox box_;
  std::vector<Predator> predators_;
  std::vector<Catch> catches_;
  long strikes_ = 0, misses_ = 0;
};

}  // namespace flock2
