#include "flock2/flight/flight_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flock2 {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("flight parameters: ") + what);
}

const FlightParams& validated(const FlightParams& p) {
  require(p.mass > 0, "mass must be > 0 kg");
  require(p.air_density > 0, "air_density must be > 0 kg/m^3");
  require(p.gravity > 0, "gravity must be > 0 m/s^2 (the trim needs weight to balance)");
  require(p.inertia.roll > 0 && p.inertia.yaw > 0 && p.inertia.pitch > 0,
          "inertia moments must be > 0 kg m^2");
  require(p.thrust >= 0, "thrust must be >= 0 N");
  require(p.min_speed >= 0 && p.min_speed < p.max_speed,
          "speeds need 0 <= min_speed < max_speed (m/s)");
  require(p.speed_band_gain >= 0, "speed_band_gain must be >= 0 per m/s");
  require(p.cruise_hold_time >= 0, "cruise_hold_time must be >= 0 s");
  require(p.cruise_speed > 0, "cruise_speed must be > 0 m/s");
  require(p.reaction_time > 0, "reaction_time must be > 0 s");
  require(p.dynamic_stability >= 0, "dynamic_stability must be >= 0");
  require(p.attitude_bandwidth > 0, "attitude_bandwidth must be > 0");
  require(p.attitude_damping > 0, "attitude_damping must be > 0");
  require(p.level_gain >= 0, "level_gain must be >= 0");
  require(p.usable_lift_fraction > 0 && p.usable_lift_fraction <= 1,
          "usable_lift_fraction must be in (0, 1]");
  return p;
}

}  // namespace

FlightModel::FlightModel(const FlightParams& params)
    : params_(validated(params)),
      wing_(params),
      inertia_(params.inertia.roll, params.inertia.yaw, params.inertia.pitch) {
  const FlightParams& p = params_;
  trim_pressure_ = p.mass * p.gravity / (p.wing_area * p.lift_coefficient_trim);
  trim_speed_ = std::sqrt(2.0 * trim_pressure_ / p.air_density);
  omega_n_ = p.attitude_bandwidth / p.reaction_time;
}

Vec3 airflowDirection(const BodyState& state, const BodyFrame& frame, const Vec3& wind) {
  return motionDirection(state.velocity - wind, frame);
}

double angleOfAttack(const BodyFrame& frame, const Vec3& airflow) {
  // Airflow in body coordinates; a nose-up body sees the flow arriving from below (-U).
  return std::atan2(-airflow.dot(frame.up), airflow.dot(frame.forward));
}

double speedBandFactor(const FlightParams& p, double airspeed) {
  double f = 1.0;
  if (airspeed < p.min_speed) f = 1.0 + p.speed_band_gain * (p.min_speed - airspeed);
  if (airspeed > p.max_speed) f = std::max(0.0, 1.0 - p.speed_band_gain * (airspeed - p.max_speed));
  if (p.cruise_hold_time > 0 && p.thrust > 0) {  // the speed hold, as a share of k_power
    f = std::max(0.0, f + p.mass * (p.cruise_speed - airspeed) / (p.cruise_hold_time * p.thrust));
  }
  return f;
}

AeroForces aerodynamicForces(const FlightModel& model, const BodyState& state, const Vec3& wind) {
  const FlightParams& p = model.params();
  const BodyFrame frame = BodyFrame::of(state.orientation);
  const Vec3 flow = airflowDirection(state, frame, wind);
  AeroForces f;
  f.airspeed = (state.velocity - wind).norm();
  f.dynamic_pressure = 0.5 * p.air_density * f.airspeed * f.airspeed;
  f.angle_of_attack = angleOfAttack(frame, flow);
  const double qa = f.dynamic_pressure * p.wing_area;
  f.lift = qa * model.wing().liftCoefficient(f.angle_of_attack) * frame.up;
  f.drag = -qa * model.wing().dragCoefficient(f.angle_of_attack) * flow;
  f.thrust_factor = speedBandFactor(p, f.airspeed);
  f.thrust = f.thrust_factor * p.thrust * flow;
  f.gravity = Vec3(0.0, -p.mass * p.gravity, 0.0);
  return f;
}

}  // namespace flock2
