#include "flock2/analysis/field_observables.hpp"

#include <cassert>
#include <limits>

#include "flock2/analysis/flock_clusters.hpp"

namespace flock2 {

FieldObservables measureField(std::span<const Vec3> positions, std::span<const Vec3> velocities,
                              const PeriodicBox& box, const FieldParams& params) {
  assert(positions.size() == velocities.size());
  FieldObservables f;
  f.birds = int(positions.size());
  if (positions.empty()) return f;
  const FlockClusters clusters = findClusters(positions, box, params.link_distance);
  f.flock_birds = clusters.size[0];
  f.second_cluster = clusters.size.size() > 1 ? clusters.size[1] : 0;
  for (int s : clusters.size) f.subflocks += s >= params.min_subflock;

  for (int c = 0; c < int(clusters.size.size()); ++c) {
    if (c > 0 && clusters.size[std::size_t(c)] < params.correlation_min_birds) break;
    const std::vector<int> members = clusters.members(c);
    std::vector<Vec3> p, v;
    p.reserve(members.size()), v.reserve(members.size());
    for (int i : members) {
      p.push_back(clusters.unwrapped[std::size_t(i)]);
      v.push_back(velocities[std::size_t(i)]);
    }
    if (c == 0) {
      const FlockBorder border(p, params.border_samples);
      f.hull_volume = border.volume();
      f.spacing = measureSpacing(p, border, params.spacing);
      f.order = measureOrder(v, p);
      f.shape = measureShape(p, f.order.mean_velocity, params.gravity);
    }
    f.correlations.push_back(
        {c, int(members.size()), measureCorrelation(p, v, params.correlation)});
  }
  return f;
}

namespace {

constexpr int kRanksInColumns = 10;  // r_1 .. r_10, as Ballerini et al. 2008 (PNAS)

}  // namespace

const std::vector<std::string>& observableColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"time_s",         "birds",     "flock_birds",
                                  "flock_fraction", "subflocks", "second_cluster_birds"};
    for (const char* suffix : {"_m", "_raw_m"}) {
      for (int n = 1; n <= kRanksInColumns; ++n)
        c.push_back('r' + std::to_string(n).append(suffix));
    }
    c.insert(c.end(), {"r1_counted",
                       "density_per_m3",
                       "border_layer_m",
                       "border_birds",
                       "border_density_per_m3",
                       "interior_density_per_m3",
                       "border_interior_density_ratio",
                       "border_r1_m",
                       "interior_r1_m",
                       "hull_volume_m3",
                       "I1_m",
                       "I2_m",
                       "I3_m",
                       "I2_over_I1",
                       "I3_over_I1",
                       "thin_axis_gravity_deg",
                       "velocity_gravity_deg",
                       "velocity_long_axis_deg",
                       "velocity_thin_axis_deg",
                       "polarization",
                       "milling",
                       "mean_speed_mps",
                       "speed_sd_mps",
                       "flock_size_L_m",
                       "xi_velocity_m",
                       "xi_speed_m",
                       "xi_velocity_over_L",
                       "xi_speed_over_L"});
    return c;
  }();
  return columns;
}

std::vector<double> observableValues(double time, const FieldObservables& f) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v = {time,
                           double(f.birds),
                           double(f.flock_birds),
                           f.birds ? double(f.flock_birds) / f.birds : 0.0,
                           double(f.subflocks),
                           double(f.second_cluster)};
  const FlockSpacing& s = f.spacing;
  for (int n = 0; n < kRanksInColumns; ++n) {
    v.push_back(std::size_t(n) < s.corrected.size() ? s.corrected[std::size_t(n)] : nan);
  }
  for (int n = 0; n < kRanksInColumns; ++n) {
    v.push_back(std::size_t(n) < s.uncorrected.size() ? s.uncorrected[std::size_t(n)] : nan);
  }
  const FlockShape& sh = f.shape;
  const CorrelationFunction* c = f.correlations.empty() ? nullptr : &f.correlations[0].function;
  const double L = c ? c->size : nan;
  v.insert(v.end(), {s.counted.empty() ? 0.0 : double(s.counted[0]),
                     s.density,
                     s.border_layer,
                     double(s.border_birds),
                     s.border_density,
                     s.interior_density,
                     s.interior_density > 0 ? s.border_density / s.interior_density : nan,
                     s.border_r1,
                     s.interior_r1,
                     f.hull_volume,
                     sh.axis_length[0],
                     sh.axis_length[1],
                     sh.axis_length[2],
                     sh.ratio21,
                     sh.ratio31,
                     sh.thin_axis_to_gravity_deg,
                     sh.velocity_to_gravity_deg,
                     sh.velocity_to_long_axis_deg,
                     sh.velocity_to_thin_axis_deg,
                     f.order.polarization,
                     f.order.milling,
                     f.order.mean_speed,
                     f.order.speed_spread,
                     L,
                     c ? c->xi_velocity : nan,
                     c ? c->xi_speed : nan,
                     c && L > 0 ? c->xi_velocity / L : nan,
                     c && L > 0 ? c->xi_speed / L : nan});
  assert(v.size() == observableColumns().size());
  return v;
}

}  // namespace flock2
