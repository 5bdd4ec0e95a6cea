#include "flock2/flight/flight_step.hpp"

#include <algorithm>

namespace flock2 {

FlightOutput fly(const FlightModel& model, const BodyState& state, const TurnDemand& demand,
                 const Vec3& wind, double dt) {
  FlightOutput out;
  out.aero = aerodynamicForces(model, state, wind);
  out.force = out.aero.total();
  out.target = attitudeTarget(model, state, demand, wind, dt);
  const BodyFrame frame = BodyFrame::of(state.orientation);
  const Vec3 flow = airflowDirection(state, frame, wind);
  const Mat3 inertia = worldInertia(model, state.orientation);
  const double q = out.aero.dynamic_pressure;
  out.restoring_torque = stabilityTorque(model, frame, inertia, flow, q);
  out.torque = controlTorque(model, state, out.target, inertia, flow, q, dt) + out.restoring_torque;
  return out;
}

Vec3 kinematicVelocity(const FlightModel& model, const BodyState& state, const TurnDemand& demand,
                       double dt) {
  const BodyFrame frame = BodyFrame::of(state.orientation);
  return demandRotation(frame, demand, dt, model.params().reaction_time) * state.velocity;
}

ForceFlight flyByForce(const FlightModel& model, const BodyState& state, const Vec3& social_force,
                       double min_speed, double dt) {
  const FlightParams& p = model.params();
  ForceFlight out;
  const Vec3 next = state.velocity + social_force * (dt / p.mass);
  const double speed = next.norm();
  const double target = std::clamp(speed, min_speed, p.max_speed);
  const Vec3 dir = speed > 1e-9 ? Vec3(next / speed) : BodyFrame::of(state.orientation).forward;
  out.speed_force = (target * dir - next) * (p.mass / dt);
  out.flight.force = social_force + out.speed_force;
  AttitudeTarget& attitude = out.flight.target;
  attitude.orientation = levelOrientationOr(dir, state.orientation);
  attitude.angular_velocity =
      state.velocity.norm() > 1e-6
          ? Vec3(dir.cross(out.flight.force / p.mass) / state.velocity.norm())
          : Vec3::Zero();
  const Mat3 inertia = worldInertia(model, state.orientation);
  out.flight.torque = controlTorque(model, state, attitude, inertia, dir, 0.0, dt);
  return out;
}

}  // namespace flock2
