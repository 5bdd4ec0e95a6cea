#include "flock2/flight/flight_step.hpp"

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
  out.torque = controlTorque(model, state, out.target, inertia, flow, q) + out.restoring_torque;
  return out;
}

}  // namespace flock2
