#pragma once
// The flight model of one bird species: constants derived once from FlightParams, and the
// aerodynamic forces on a body. Pure functions of Eigen types; no Bullet.

#include "flock2/flight/body_state.hpp"
#include "flock2/flight/flight_params.hpp"
#include "flock2/flight/wing_profile.hpp"

namespace flock2 {

/// Constants derived once from FlightParams (docs/design.md, "The torque-driven flight model").
/// Immutable; shared by all birds of a species and read concurrently by the step.
class FlightModel {
 public:
  /// Validates `params` and derives the model. Throws std::invalid_argument naming the
  /// offending parameter when a value is impossible.
  explicit FlightModel(const FlightParams& params);

  const FlightParams& params() const { return params_; }
  const WingProfile& wing() const { return wing_; }
  /// Principal inertia (roll about F, yaw about U, pitch about S) as a body-frame diagonal.
  const Vec3& inertiaDiagonal() const { return inertia_; }
  /// Level-flight trim speed: lift at C_L,trim equals the weight [m/s] (10.0 for Appendix A).
  double trimSpeed() const { return trim_speed_; }
  /// Dynamic pressure at the trim speed [Pa].
  double trimDynamicPressure() const { return trim_pressure_; }
  /// Attitude servo natural frequency omega_n = attitude_bandwidth / k_r [rad/s].
  double attitudeFrequency() const { return omega_n_; }

 private:
  FlightParams params_;
  WingProfile wing_;
  Vec3 inertia_;
  double trim_speed_;
  double trim_pressure_;
  double omega_n_;
};

/// The four forces on a bird in one substep [N], world frame, with the quantities that set them.
struct AeroForces {
  Vec3 lift = Vec3::Zero();  ///< q A C_L(alpha) along the body up axis
  Vec3 drag = Vec3::Zero();  ///< q A C_D(alpha) against the airflow
  /// thrust_factor * k_power along the airflow v - wind (eq. 23's direction of motion, through
  /// the air; in still air along v)
  Vec3 thrust = Vec3::Zero();
  Vec3 gravity = Vec3::Zero();  ///< m g along world -y
  double angle_of_attack = 0;   ///< alpha [rad], positive nose up relative to the airflow
  double airspeed = 0;          ///< |v - wind| [m/s]
  double dynamic_pressure = 0;  ///< q = rho airspeed^2 / 2 [Pa]
  double thrust_factor = 1;     ///< speed-band modulation of k_power, >= 0

  Vec3 total() const { return lift + drag + thrust + gravity; }
};

/// Direction of the airflow the bird flies into (unit, world): (v - wind) normalised, or the
/// body forward axis when the airspeed is below 1e-6 m/s.
Vec3 airflowDirection(const BodyState& state, const BodyFrame& frame, const Vec3& wind);

/// Angle of attack [rad] of a body frame in an airflow direction: the angle, in the body's
/// symmetry plane, from the airflow to the forward axis, positive nose up.
double angleOfAttack(const BodyFrame& frame, const Vec3& airflow_direction);

/// Thrust factor of the speed band (FlightParams::speed_band_gain): 1 inside [v_min, v_max],
/// raised below, cut (never below 0) above.
double speedBandFactor(const FlightParams& params, double airspeed);

/// Lift, drag, thrust and gravity on a body in `wind` [m/s] (paper eqs. 20-24; docs/design.md,
/// "The torque-driven flight model").
AeroForces aerodynamicForces(const FlightModel& model, const BodyState& state, const Vec3& wind);

}  // namespace flock2
