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

/// The kinematic comparison mode (the author's program): the velocity rotated by the demand
/// (eqs. 17-19 applied to the direction of motion) [m/s]. The bird then flies straight and level
/// along it: fly() with no demand, from a state with this velocity.
Vec3 kinematicVelocity(const FlightModel& model, const BodyState& state, const TurnDemand& demand,
                       double dt);

/// What the Reynolds baseline applies to one bird in a substep.
struct ForceFlight {
  FlightOutput flight;  ///< force = social + speed_force; torque toward the velocity (only these
                        ///< and target are set)
  Vec3 speed_force = Vec3::Zero();  ///< the force that holds the speed in [min_speed, v_max] [N]
};

/// The Reynolds baseline's flight (paper section 3.1): the social force, a force that keeps the
/// speed after it in [min_speed, max_speed] (the paper's 10 m/s floor), and a torque that holds
/// the body level along the velocity. `social_force` [N], `min_speed` [m/s], dt [s].
ForceFlight flyByForce(const FlightModel& model, const BodyState& state, const Vec3& social_force,
                       double min_speed, double dt);

}  // namespace flock2
