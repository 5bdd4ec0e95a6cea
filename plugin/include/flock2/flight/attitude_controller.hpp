#pragma once
// The attitude controller: from a turn demand to the torque that flies the bird there
// (docs/design.md, "The torque-driven flight model"). Pure functions of Eigen types; no Bullet.

#include "flock2/flight/body_state.hpp"
#include "flock2/flight/flight_model.hpp"

namespace flock2 {

/// A turn demand in the bird's own frame [rad] (paper eq. 15, T_total): positive yaw turns
/// toward the side axis S (right), positive pitch toward the up axis U. The bird turns at the
/// rate T / k_r (paper eqs. 17-19).
struct TurnDemand {
  double yaw = 0.0;
  double pitch = 0.0;
};

/// The demand that rotates a bird's path by the world rotation vector `rotation` (axis times
/// angle [rad]), expressed about the body's -U (yaw) and S (pitch) axes; the roll part is
/// dropped. Exact for large angles, unlike atan/asin of a local direction.
TurnDemand demandFromRotation(const BodyFrame& frame, const Vec3& rotation);

/// Paper eqs. 17-19: the rotation Q_theta * Q_psi that deflects a heading by (dt/k_r) T_psi
/// about -U (right turn positive) and (dt/k_r) T_theta about S.
Quat demandRotation(const BodyFrame& frame, const TurnDemand& demand, double dt,
                    double reaction_time);

/// The airspeed below which the target turn rate a_perp / V is taken at this airspeed [m/s].
/// Ours: a bird this slow is not flying (stalled, or in contact), and g / V would otherwise ask
/// for an unbounded rate, and so an unbounded torque, as V goes to 0.
inline constexpr double kMinTurnAirspeed = 1.0;

/// What the controller wants the body to do in this substep.
struct AttitudeTarget {
  Vec3 deflected_heading = Vec3::Zero();  ///< F' of paper eq. 19 (body forward deflected)
  Vec3 path_rate = Vec3::Zero();   ///< demanded rotation rate of the flight path [rad/s], world
  Vec3 lift_accel = Vec3::Zero();  ///< lift per mass the controller asks for [m/s^2], world
  Quat orientation = Quat::Identity();   ///< attitude that realises it
  Vec3 angular_velocity = Vec3::Zero();  ///< rate of that attitude (the path's turn) [rad/s]
  double angle_of_attack = 0.0;          ///< commanded alpha [rad]
  double bank = 0.0;                     ///< commanded bank angle [rad], right wing down positive
  bool lift_limited = false;             ///< the turn asked for more than the usable lift
};

/// Forms F' and the attitude of a coordinated turn along the deflected path: the lift vector
/// that bends the path at the demanded rate and carries the weight, its bank and angle of
/// attack. A path-levelling pitch demand -level_gain * gamma about the horizontal is added.
/// When the lift needed exceeds the usable lift, the turn is reduced and the weight kept.
AttitudeTarget attitudeTarget(const FlightModel& model, const BodyState& state,
                              const TurnDemand& demand, const Vec3& wind, double dt);

/// Aerodynamic restoring torque toward the direction of motion [N m] (dynamic stability, k_s):
/// k_s (q / q_trim) omega_n^2 I_world theta, theta the rotation vector from F to the airflow.
Vec3 stabilityTorque(const FlightModel& model, const BodyFrame& frame, const Mat3& world_inertia,
                     const Vec3& airflow_direction, double dynamic_pressure);

/// The bird's own control torque [N m]: a PD law on the orientation error with gains from k_r
/// (omega_n^2, 2 zeta omega_n), feed-forward of the target rate, gyroscopic compensation, and
/// cancellation of the restoring torque at the target attitude. Under AttitudeServo::kImplicit
/// the gains act on the error predicted at the end of the substep `dt` [s] (unused otherwise).
Vec3 controlTorque(const FlightModel& model, const BodyState& state, const AttitudeTarget& target,
                   const Mat3& world_inertia, const Vec3& airflow_direction,
                   double dynamic_pressure, double dt);

/// Whether a substep `dt` [s] integrates the attitude servo stably. Bullet's semi-implicit
/// Euler step of a damped oscillator x'' = -w^2 x - 2 zeta w x' is stable for
/// w dt < 2 / (zeta + sqrt(zeta^2 + 1)) (its two eigenvalues inside the unit circle). The
/// stiffest mode is the servo plus the weathercock torque at max_speed:
/// w^2 = omega_n^2 (1 + k_s (v_max / v_trim)^2), with damping zeta omega_n / w. Under
/// AttitudeServo::kImplicit only the weathercock part is stepped explicitly, and the limit is
/// where that mode stops decaying (infinite with k_s = 0).
struct AttitudeStepCheck {
  double omega = 0;          ///< w, the stiffest mode [rad/s]
  double omega_dt = 0;       ///< w dt
  double limit = 0;          ///< the largest stable w dt
  double max_dt = 0;         ///< the largest stable dt at this bandwidth [s]
  double max_bandwidth = 0;  ///< the largest stable attitude_bandwidth at this dt
  bool stable() const { return omega_dt < limit; }
};
AttitudeStepCheck attitudeStepCheck(const FlightModel& model, double dt);

/// World-frame inertia tensor R diag(I) R^T of a body [kg m^2].
Mat3 worldInertia(const FlightModel& model, const Quat& orientation);

}  // namespace flock2
