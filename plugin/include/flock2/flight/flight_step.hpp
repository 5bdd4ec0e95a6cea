#pragma once
// One substep of flight for one bird: the force and torque to apply, and why.

#include "flock2/flight/attitude_controller.hpp"
#include "flock2/flight/flight_model.hpp"

namespace flock2 {

/// Force and torque for one bird and one substep, with the telemetry that explains them.
struct FlightOutput {
  Vec3 force = Vec3::Zero();             ///< lift + drag + thrust + gravity [N], world
  Vec3 torque = Vec3::Zero();            ///< control + restoring torque [N m], world
  AeroForces aero;                       ///< the four forces and alpha, airspeed, thrust factor
  AttitudeTarget target;                 ///< F', commanded attitude, bank, angle of attack
  Vec3 restoring_torque = Vec3::Zero();  ///< the dynamic-stability part of `torque` [N m]
};

/// Flies one bird for one substep of `dt` [s]: forces from the current state (paper eqs.
/// 20-24), torque toward the attitude that realises `demand` (eqs. 17-19). `wind` [m/s].
FlightOutput fly(const FlightModel& model, const BodyState& state, const TurnDemand& demand,
                 const Vec3& wind, double dt);

}  // namespace flock2
