#pragma once
// A turn planted in a lattice of birds: it starts at one bird and travels outward at a set speed.

#include <cmath>
#include <numbers>

#include "analysis/field_test_shapes.hpp"
#include "flock2/analysis/flock_tracks.hpp"

namespace flock2::test {

/// A turn that spreads from `source` at `speed` [m/s] through a lattice flying +x at 10 m/s:
/// bird i begins a 60 degree level turn toward +z at t_i = start + |x_i(0) - source| / speed,
/// its heading easing in and out over `turn` seconds (psi = Psi (1 - cos(pi s)) / 2). The body
/// yaws with the path (omega = -psi' y), so both the radial and the angular acceleration follow.
/// With `banked` the body also rolls into the turn by atan(v psi' / g), the coordinated bank
/// (its angular velocity stays the yaw rate's).
inline FlockTracks plantedTurn(const std::vector<Vec3>& lattice, const Vec3& source, double speed,
                               double start, double turn, double duration, double step,
                               bool banked = false) {
  const double total = 60.0 * std::numbers::pi / 180.0, v0 = 10.0;
  std::vector<double> t_turn;
  for (const Vec3& p : lattice) t_turn.push_back(start + (p - source).norm() / speed);
  FlockTracks tracks;
  std::vector<Vec3> pos = lattice, vel(lattice.size()), omega(lattice.size());
  std::vector<Quat> q(lattice.size());
  PeriodicBox open;
  for (long k = 0; k * step <= duration + 1e-9; ++k) {
    const double t = k * step;
    for (std::size_t i = 0; i < lattice.size(); ++i) {
      const double s = std::clamp((t - t_turn[i]) / turn, 0.0, 1.0);
      const double psi = total * (1 - std::cos(std::numbers::pi * s)) / 2;
      const double rate =
          (s > 0 && s < 1) ? total * std::numbers::pi / (2 * turn) * std::sin(std::numbers::pi * s)
                           : 0.0;
      vel[i] = v0 * Vec3(std::cos(psi), 0, std::sin(psi));
      omega[i] = -rate * Vec3::UnitY();
      q[i] = Quat(Eigen::AngleAxisd(-psi, Vec3::UnitY()));
      if (banked) q[i] = q[i] * Quat(Eigen::AngleAxisd(std::atan(v0 * rate / 9.81), Vec3::UnitX()));
    }
    tracks.append(t, pos, vel, open, q, omega);
    for (std::size_t i = 0; i < lattice.size(); ++i) pos[i] += vel[i] * step;
  }
  return tracks;
}

}  // namespace flock2::test
