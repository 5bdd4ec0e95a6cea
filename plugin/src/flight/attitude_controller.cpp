#include "flock2/flight/attitude_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flock2 {
namespace {

// Rotation vector (axis * angle) [rad] of a unit quaternion, shortest way round.
Vec3 rotationVector(Quat q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

// Rotation vector taking unit vector a onto unit vector b [rad].
Vec3 rotationBetween(const Vec3& a, const Vec3& b) {
  const Vec3 axis = a.cross(b);
  const double s = axis.norm();
  if (s < 1e-12) return Vec3::Zero();  // parallel (or exactly opposite: no preferred axis)
  return (std::atan2(s, a.dot(b)) / s) * axis;
}

Vec3 perpendicularTo(const Vec3& v, const Vec3& unit) {
  return v - v.dot(unit) * unit;
}

}  // namespace

TurnDemand demandFromRotation(const BodyFrame& frame, const Vec3& rotation) {
  return {-rotation.dot(frame.up), rotation.dot(frame.side)};
}

Quat demandRotation(const BodyFrame& frame, const TurnDemand& d, double dt, double k_r) {
  const double scale = dt / k_r;
  const Quat yaw(Eigen::AngleAxisd(scale * d.yaw, -frame.up));
  const Quat pitch(Eigen::AngleAxisd(scale * d.pitch, frame.side));
  return pitch * yaw;
}

AttitudeTarget attitudeTarget(const FlightModel& model, const BodyState& state,
                              const TurnDemand& demand, const Vec3& wind, double dt) {
  const FlightParams& p = model.params();
  const BodyFrame frame = BodyFrame::of(state.orientation);
  const Vec3 flow = airflowDirection(state, frame, wind);
  const double speed = (state.velocity - wind).norm();
  AttitudeTarget t;

  // Paper eqs. 17-19 plus the path-levelling demand about the horizontal axis.
  const Quat q_demand = demandRotation(frame, demand, dt, p.reaction_time);
  t.deflected_heading = q_demand * frame.forward;
  Vec3 rate = rotationVector(q_demand) / dt;
  const Vec3 horizontal = flow.cross(kWorldUp);
  if (horizontal.squaredNorm() > 1e-12) {
    rate += (-p.level_gain * pathAngleOf(flow) / p.reaction_time) * horizontal.normalized();
  }
  t.path_rate = rate;

  // Lift per mass that bends the path at that rate and carries the weight (perpendicular parts).
  const Vec3 turn_accel = speed * rate.cross(flow);
  const Vec3 weight_support = -perpendicularTo(Vec3(0.0, -p.gravity, 0.0), flow);
  Vec3 lift = weight_support + turn_accel;
  const double qa = 0.5 * p.air_density * speed * speed * p.wing_area;
  const double usable = qa * model.wing().maxLift() * p.usable_lift_fraction / p.mass;
  if (lift.norm() > usable) {
    t.lift_limited = true;
    const double ws = weight_support.norm();
    if (ws >= usable) {
      lift = weight_support * (usable / std::max(ws, 1e-12));
    } else {
      // Largest s in [0, 1] with |weight_support + s turn_accel| = usable.
      const double a = turn_accel.squaredNorm();
      const double b = weight_support.dot(turn_accel);
      const double c = ws * ws - usable * usable;
      const double s = (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a;
      lift = weight_support + std::clamp(s, 0.0, 1.0) * turn_accel;
    }
  }
  t.lift_accel = lift;

  // Lift direction sets the bank; its size the angle of attack (one cosine correction, since
  // only cos(alpha) of the body-up lift is perpendicular to the flow).
  const double lift_size = lift.norm();
  Vec3 lift_dir;
  if (lift_size > 1e-3 * p.gravity) {
    lift_dir = lift / lift_size;
  } else {
    // Near zero g: keep the current roll. If the body's up axis lies along the flow (a vertical
    // airflow seen belly-first), its forward axis is across the flow instead; failing both, any
    // direction across the flow (world up could be along a vertical flow itself).
    lift_dir = perpendicularTo(frame.up, flow);
    if (lift_dir.squaredNorm() <= 1e-12) lift_dir = perpendicularTo(frame.forward, flow);
    lift_dir = lift_dir.squaredNorm() > 1e-12 ? Vec3(lift_dir.normalized()) : flow.unitOrthogonal();
  }
  const double cl = qa > 1e-9 ? p.mass * lift_size / qa : model.wing().maxLift();
  double alpha = model.wing().angleForLift(cl);
  alpha = model.wing().angleForLift(cl / std::max(std::cos(alpha), 0.5));
  t.angle_of_attack = alpha;

  const Vec3 f_d = std::cos(alpha) * flow + std::sin(alpha) * lift_dir;
  const Vec3 u_d = -std::sin(alpha) * flow + std::cos(alpha) * lift_dir;
  Mat3 r;
  r.col(0) = f_d;
  r.col(1) = u_d;
  r.col(2) = f_d.cross(u_d);
  t.orientation = Quat(r).normalized();
  t.bank = bankAngleOf({r.col(0), r.col(1), r.col(2)});
  // The body turns with the path the commanded lift produces: a_perp / V. Below
  // kMinTurnAirspeed the bird is not flying (a stall, a contact) and the rate would grow without
  // bound as g / V; the rate is taken at that airspeed instead.
  t.angular_velocity =
      speed > 1e-6 ? Vec3(flow.cross(lift + perpendicularTo(Vec3(0.0, -p.gravity, 0.0), flow)) /
                          std::max(speed, kMinTurnAirspeed))
                   : Vec3::Zero();
  return t;
}

namespace {

// Whether one mode, stepped as Bullet steps a body (v += dt a; x += dt v), decays, with
// a = -(k_i (x + dt v) + c_i v) / (1 + c_i dt + k_i dt^2) - k_e x: the implicit gains act on
// the predicted end of the step, the explicit stiffness k_e on its start. The step's matrix
// [[1 + dt A, dt B], [A, B]] has det B and trace 1 + dt A + B; both eigenvalues are inside
// the unit circle iff |B| < 1 and |1 + dt A + B| < 1 + B (Jury).
bool steppedModeDecays(double k_i, double c_i, double k_e, double dt) {
  const double d = 1.0 + c_i * dt + k_i * dt * dt;
  const double a = -dt * (k_i / d + k_e);
  const double b = 1.0 - dt * (k_i * dt + c_i) / d;
  const double trace = 1.0 + dt * a + b;
  return std::abs(b) < 1.0 && std::abs(trace) < 1.0 + b;
}

}  // namespace

AttitudeStepCheck attitudeStepCheck(const FlightModel& model, double dt) {
  const FlightParams& p = model.params();
  const double omega_n = model.attitudeFrequency();
  const double speed_ratio = p.max_speed / model.trimSpeed();
  // Every stiffness is a multiple of omega_n^2, so the stiffest mode scales with the bandwidth.
  const double weathercock = p.dynamic_stability * speed_ratio * speed_ratio;  // / omega_n^2
  const double stiffness_factor = std::sqrt(1.0 + weathercock);
  AttitudeStepCheck c;
  c.omega = omega_n * stiffness_factor;
  c.omega_dt = c.omega * dt;
  // x = omega_n dt at which the stiffest mode stops decaying.
  double x_limit;
  if (p.attitude_servo == AttitudeServo::kExplicit) {
    const double zeta = p.attitude_damping / stiffness_factor;
    x_limit = 2.0 / (zeta + std::sqrt(zeta * zeta + 1.0)) / stiffness_factor;
  } else {
    // The servo is stable at any x; the explicit weathercock torque is not: bisect (the mode
    // decays below the limit and grows above it).
    const auto decays = [&](double x) {
      return steppedModeDecays(x * x, 2.0 * p.attitude_damping * x, weathercock * x * x, 1.0);
    };
    double lo = 0.0, hi = 1e3;
    if (decays(hi)) {
      x_limit = std::numeric_limits<double>::infinity();
    } else {
      for (int i = 0; i < 200; ++i) (decays(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
      x_limit = lo;
    }
  }
  c.limit = x_limit * stiffness_factor;
  c.max_dt = x_limit / omega_n;
  c.max_bandwidth = p.attitude_bandwidth * x_limit / (omega_n * dt);
  return c;
}

Mat3 worldInertia(const FlightModel& model, const Quat& orientation) {
  const Mat3 r = orientation.toRotationMatrix();
  return r * model.inertiaDiagonal().asDiagonal() * r.transpose();
}

Vec3 stabilityTorque(const FlightModel& model, const BodyFrame& frame, const Mat3& inertia,
                     const Vec3& flow, double q) {
  const double omega_n = model.attitudeFrequency();
  const double stiffness =
      model.params().dynamic_stability * (q / model.trimDynamicPressure()) * omega_n * omega_n;
  return stiffness * (inertia * rotationBetween(frame.forward, flow));
}

Vec3 controlTorque(const FlightModel& model, const BodyState& state, const AttitudeTarget& target,
                   const Mat3& inertia, const Vec3& flow, double q, double dt) {
  const double omega_n = model.attitudeFrequency();
  const double k = omega_n * omega_n;
  const double c = 2.0 * model.params().attitude_damping * omega_n;
  const Vec3 error = rotationVector(target.orientation * state.orientation.conjugate());
  const Vec3 rate_error = target.angular_velocity - state.angular_velocity;
  Vec3 accel;
  if (model.params().attitude_servo == AttitudeServo::kExplicit) {
    accel = k * error + c * rate_error;
  } else {
    // The gains on the error and rate error predicted at the end of the substep (stable PD).
    accel = (k * (error + dt * rate_error) + c * rate_error) / (1.0 + c * dt + k * dt * dt);
  }
  const Vec3& w = state.angular_velocity;
  const Vec3 restoring_at_target =
      stabilityTorque(model, BodyFrame::of(target.orientation), inertia, flow, q);
  return inertia * accel + w.cross(inertia * w) - restoring_at_target;
}

}  // namespace flock2
