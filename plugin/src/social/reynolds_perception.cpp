#include "flock2/social/reynolds_perception.hpp"

#include <algorithm>
#include <cassert>

namespace flock2 {

ReynoldsPerception::ReynoldsPerception(const ReynoldsParams& params, double mass,
                                       const PeriodicBox& box, const AltitudeLimits& limits,
                                       double ground_band, double ceiling_band)
    : params_(params),
      mass_(mass),
      box_(box),
      limits_(limits),
      ground_band_(ground_band),
      ceiling_band_(ceiling_band) {}

void ReynoldsPerception::computeForces(const SubstepView& view, std::span<Vec3> forces) {
  assert(view.neighbours && "ReynoldsPerception needs the flock's neighbour search");
  const FlockSnapshot& s = view.snapshot;
  const Neighbourhood& nb = *view.neighbours;
  const std::int64_t n = std::int64_t(s.size());
  const ReynoldsParams& r = params_;
#pragma omp parallel for num_threads(view.threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    Vec3 f = Vec3::Zero();
    const int k = nb.count[i];
    if (k > 0) {
      Vec3 away = Vec3::Zero(), mean_v = Vec3::Zero(), mean_d = Vec3::Zero();
      for (int m = 0; m < k; ++m) {
        const std::int32_t j = nb.nearest[i][m];
        const Vec3 d = box_.displacement(s.position[i], s.position[j]);
        const double len = d.norm();
        if (len > 0) away += d / len;
        mean_v += s.velocity[j];
        mean_d += d;
      }
      f += -r.avoid * away / k + r.align * (mean_v / k - s.velocity[i]) + r.cohesion * mean_d / k;
    }
    const double h = s.position[i].y() - limits_.ground;
    const double depth = limits_.ceiling - s.position[i].y();
    double a = 0.0;
    if (ground_band_ > 0 && h < ground_band_)
      a += r.altitude_accel * (1 - std::max(h, 0.0) / ground_band_);
    if (ceiling_band_ > 0 && depth < ceiling_band_) {
      a -= r.altitude_accel * (1 - std::max(depth, 0.0) / ceiling_band_);
    }
    f.y() += mass_ * a;
    forces[i] = f;
  }
}

}  // namespace flock2
