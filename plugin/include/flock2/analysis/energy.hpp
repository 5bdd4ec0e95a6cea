#pragma once
// The energy analysis of paper section 3.1 (eqs. 26-29) and a work-rate accounting beside it.

#include <cstdint>
#include <span>
#include <vector>

#include "flock2/bullet/flock.hpp"
#include "flock2/io/state_stream.hpp"

namespace flock2 {

/// Power terms of one bird in one substep [W] (speed [m/s]).
struct PowerTerms {
  // The paper's residual-force accounting (section 3.1, eqs. 26-29).
  double lift = 0;   ///< P_lift = |F_lift| s
  double drag = 0;   ///< P_drag = |F_drag| s
  double accel = 0;  ///< P_accel = |F_res| (dv . v^), dv = F_res dt / m
  double turn = 0;   ///< P_turn = |F_res| |dv - (dv . v^) v^|
  double mech = 0;   ///< P_mech = P_lift + P_drag + P_accel + P_turn
  double speed = 0;  ///< s = |v|
  // The work-rate accounting: what each force delivers, F . v.
  double thrust_work = 0;      ///< thrust (Flock2; 0 for Reynolds). The kinematic velocity
                               ///< rotation does no work and is in no term.
  double social_work = 0;      ///< Reynolds: the social force (0 for Flock2, which turns by torque)
  double drag_work = 0;        ///< drag (<= 0)
  double lift_work = 0;        ///< lift: non-zero where body-up lift is tilted off the flow
  double gravity_work = 0;     ///< gravity: -m g v_y
  double speed_band_work = 0;  ///< Reynolds: the speed-band force that holds its speed floor
  /// Induced power of turning: the lift a wing needs for the path's actual perpendicular
  /// acceleration, 2 L^2 / (rho s pi b^2) (actuator disc, Pennycuick 1968), minus the same for
  /// weight support alone. Model-independent; zero in straight level flight.
  double induced_turn = 0;
};

/// The paper's residual accounting from the model's force and the lift, drag and gravity it
/// counts (eqs. 26-29), for a bird moving at `velocity` [m/s]; mass [kg], dt [s].
PowerTerms residualPowers(const Vec3& model_force, const Vec3& lift, const Vec3& drag,
                          const Vec3& gravity, const Vec3& velocity, double mass, double dt);

/// Induced power of turning [W] (see PowerTerms::induced_turn) for a path acceleration
/// `accel` [m/s^2] at `velocity`.
double inducedTurnPower(const FlightParams& p, const Vec3& accel, const Vec3& velocity);

/// All power terms of bird `i` of `flock` for its last substep. `before` is the velocity at
/// the start of the substep (the snapshot's, before any kinematic rotation) [m/s].
PowerTerms birdPowers(const Flock& flock, std::size_t i, const Vec3& before, double dt);

/// Accumulates per-bird power terms over a measurement window and gives per-bird and flock
/// means. The flock mean is the mean over birds of each bird's window mean.
class EnergyMeter {
 public:
  explicit EnergyMeter(std::size_t birds);
  /// Adds the last substep of every bird of `flock` (call after each step inside the window).
  void add(const Flock& flock, double dt);
  /// Window mean of bird i.
  PowerTerms birdMean(std::size_t i) const;
  /// Mean over birds of the window means.
  PowerTerms flockMean() const;
  long samples() const { return samples_; }
  /// Checkpoints: every bird's running sums and the sample count.
  void saveState(StateWriter& out) const;
  /// See saveState(); throws CheckpointError for another bird count.
  void loadState(StateReader& in);
  std::size_t birds() const { return sums_.size(); }

 private:
  std::vector<PowerTerms> sums_;
  long samples_ = 0;
};

/// One CSV column of PowerTerms: its name (with the unit) and the member that fills it.
struct PowerColumn {
  const char* name;
  double PowerTerms::*value;
};
/// Every PowerTerms member as a CSV column, in the order the files list them.
std::span<const PowerColumn> powerColumns();
/// The names of powerColumns(), for a CsvWriter's header.
std::vector<std::string> powerColumnNames();
/// The values of `t` in the order of powerColumns().
std::vector<double> powerValues(const PowerTerms& t);

}  // namespace flock2
