#include "flock2/analysis/energy.hpp"

#include <cmath>
#include <numbers>

namespace flock2 {

PowerTerms residualPowers(const Vec3& model_force, const Vec3& lift, const Vec3& drag,
                          const Vec3& gravity, const Vec3& velocity, double mass, double dt) {
  PowerTerms t;
  t.speed = velocity.norm();
  const Vec3 dir = t.speed > 0 ? Vec3(velocity / t.speed) : Vec3::Zero();
  t.lift = lift.norm() * t.speed;
  t.drag = drag.norm() * t.speed;
  const Vec3 residual = model_force - lift - drag - gravity;  // eq. 26
  const Vec3 dv = residual * dt / mass;                       // eq. 27
  const double along = dv.dot(dir);
  t.accel = residual.norm() * along;                     // eq. 28
  t.turn = residual.norm() * (dv - along * dir).norm();  // eq. 29
  t.mech = t.lift + t.drag + t.accel + t.turn;
  return t;
}

double inducedTurnPower(const FlightParams& p, const Vec3& accel, const Vec3& velocity) {
  const double s = velocity.norm();
  if (s < 1e-6) return 0.0;
  const Vec3 dir = velocity / s;
  const Vec3 g(0.0, -p.gravity, 0.0);
  auto perp = [&dir](const Vec3& v) { return Vec3(v - v.dot(dir) * dir); };
  const double lift_needed = p.mass * (perp(accel) - perp(g)).norm();
  const double lift_level = p.mass * perp(g).norm();
  const double disc = p.air_density * s * kPi * p.wing_span * p.wing_span;
  return 2.0 * (lift_needed * lift_needed - lift_level * lift_level) / disc;
}

PowerTerms birdPowers(const Flock& flock, std::size_t i, const Vec3& before, double dt) {
  const BirdTelemetry& t = flock.telemetry(i);
  const FlightParams& p = flock.model().params();
  const Vec3& v = t.velocity;
  PowerTerms out;
  Vec3 accel = t.flight.force / p.mass;
  if (flock.steering() == Steering::kForces) {
    // Reynolds: lift vertical and drag against the motion, emulated for the analysis only.
    const double q = 0.5 * p.air_density * v.squaredNorm() * p.wing_area;
    const Vec3 lift(0.0, q * p.lift_coefficient_trim, 0.0);
    const Vec3 drag =
        v.norm() > 0 ? Vec3(-q * p.drag_coefficient_trim * v.normalized()) : Vec3::Zero();
    const Vec3 gravity(0.0, -p.mass * p.gravity, 0.0);
    out = residualPowers(t.social_force, lift, drag, gravity, v, p.mass, dt);
    out.social_work = t.social_force.dot(v);
    out.speed_band_work = t.speed_force.dot(v);
  } else {
    const AeroForces& a = t.flight.aero;
    out = residualPowers(t.flight.force, a.lift, a.drag, a.gravity, v, p.mass, dt);
    out.thrust_work = a.thrust.dot(v);
    out.drag_work = a.drag.dot(v);
    out.lift_work = a.lift.dot(v);
    out.gravity_work = a.gravity.dot(v);
    if (flock.steering() == Steering::kKinematic) accel += (v - before) / dt;  // the rotation
  }
  out.induced_turn = inducedTurnPower(p, accel, v);
  return out;
}

EnergyMeter::EnergyMeter(std::size_t birds) : sums_(birds) {}

namespace {
void accumulate(PowerTerms& s, const PowerTerms& t, double w = 1.0) {
  s.lift += w * t.lift, s.drag += w * t.drag, s.accel += w * t.accel, s.turn += w * t.turn;
  s.mech += w * t.mech, s.speed += w * t.speed;
  s.thrust_work += w * t.thrust_work, s.social_work += w * t.social_work;
  s.drag_work += w * t.drag_work;
  s.lift_work += w * t.lift_work, s.gravity_work += w * t.gravity_work;
  s.speed_band_work += w * t.speed_band_work, s.induced_turn += w * t.induced_turn;
}
}  // namespace

void EnergyMeter::add(const Flock& flock, double dt) {
  const FlockSnapshot& s = flock.snapshot();
  for (std::size_t i = 0; i < sums_.size(); ++i) {
    accumulate(sums_[i], birdPowers(flock, i, s.velocity[i], dt));
  }
  ++samples_;
}

PowerTerms EnergyMeter::birdMean(std::size_t i) const {
  PowerTerms m;
  if (samples_ > 0) accumulate(m, sums_[i], 1.0 / double(samples_));
  return m;
}

PowerTerms EnergyMeter::flockMean() const {
  PowerTerms m;
  for (std::size_t i = 0; i < sums_.size(); ++i)
    accumulate(m, birdMean(i), 1.0 / double(sums_.size()));
  return m;
}

std::span<const PowerColumn> powerColumns() {
  static constexpr PowerColumn kColumns[] = {
      {"P_lift_W", &PowerTerms::lift},
      {"P_drag_W", &PowerTerms::drag},
      {"P_accel_W", &PowerTerms::accel},
      {"P_turn_W", &PowerTerms::turn},
      {"P_mech_W", &PowerTerms::mech},
      {"speed_mps", &PowerTerms::speed},
      {"thrust_work_W", &PowerTerms::thrust_work},
      {"social_work_W", &PowerTerms::social_work},
      {"drag_work_W", &PowerTerms::drag_work},
      {"lift_work_W", &PowerTerms::lift_work},
      {"gravity_work_W", &PowerTerms::gravity_work},
      {"speed_band_work_W", &PowerTerms::speed_band_work},
      {"induced_turn_W", &PowerTerms::induced_turn},
  };
  return kColumns;
}

std::vector<std::string> powerColumnNames() {
  std::vector<std::string> names;
  for (const PowerColumn& c : powerColumns()) names.emplace_back(c.name);
  return names;
}

std::vector<double> powerValues(const PowerTerms& t) {
  std::vector<double> values;
  for (const PowerColumn& c : powerColumns()) values.push_back(t.*c.value);
  return values;
}

void EnergyMeter::saveState(StateWriter& out) const {
  out.section("ENRG");
  out.putVector(sums_);
  out.put(std::int64_t(samples_));
}

void EnergyMeter::loadState(StateReader& in) {
  in.section("ENRG");
  in.getVector(sums_, sums_.size());
  samples_ = long(in.get<std::int64_t>());
}

}  // namespace flock2
