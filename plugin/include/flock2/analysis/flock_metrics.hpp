#pragma once
// Order and shape of a flock at one instant: polarization, clusters, spacing, extents.

#include <cstdint>
#include <span>
#include <vector>

#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/neighbours/periodic_box.hpp"

namespace flock2 {

/// Settings of the measurements (scene [output]).
struct MetricsParams {
  double cluster_distance = 5.0;  ///< birds within this distance are linked [m]
  int min_subflock = 10;          ///< a cluster of at least this many birds is a sub-flock
  double close_distance = 0.2;    ///< nearest neighbour under this counts as close [m]
  double search_radius = 10.0;    ///< nearest neighbours are looked for up to here [m]
};

/// One measurement of a flock. Distances and directions use the nearest periodic image.
struct FlockMetrics {
  double mean_speed = 0;                ///< [m/s]
  double polarization = 0;              ///< |sum of unit velocities| / N, 1 = all parallel
  double largest_cluster_fraction = 0;  ///< birds in the largest cluster / N
  int subflocks = 0;                    ///< clusters of at least min_subflock birds
  double mean_nn_distance = 0;   ///< mean nearest-neighbour distance of non-isolated birds [m]
  double close_fraction = 0;     ///< birds whose nearest neighbour is under close_distance
  double isolated_fraction = 0;  ///< birds with no other bird within search_radius
  /// Principal extents of the largest cluster [m], largest first: the axes 2 sqrt(5 lambda) of
  /// the uniform ellipsoid with the same second moments (lambda: covariance eigenvalues).
  double extent[3] = {0, 0, 0};
  double boundary_fraction = 0;  ///< birds under the peripheral boundary term
  double mean_height = 0;        ///< [m]
  double min_height = 0;         ///< [m]
  double max_height = 0;         ///< [m]

  double ratio21() const { return extent[0] > 0 ? extent[1] / extent[0] : 0; }
  double ratio31() const { return extent[0] > 0 ? extent[2] / extent[0] : 0; }
};

/// Measures flocks; keeps its scratch arrays between calls (allocates only when N grows).
class FlockMeter {
 public:
  FlockMeter(const MetricsParams& params, const PeriodicBox& box);

  /// Measures `snapshot`. `boundary_active` has one flag per bird (may be empty).
  FlockMetrics measure(const FlockSnapshot& snapshot,
                       std::span<const std::uint8_t> boundary_active);

  /// Nearest-neighbour distance of each bird in the last measure() [m] (inf if isolated).
  std::span<const double> nearestDistances() const { return nn_; }

 private:
  void buildGrid(const FlockSnapshot& s);
  template <class F>
  void forNear(const FlockSnapshot& s, std::size_t i, F&& visit) const;
  int find(int i);

  MetricsParams params_;
  PeriodicBox box_;
  double cell_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<int> cell_of_, cell_start_, order_, parent_, size_;
  std::vector<double> nn_;
};

}  // namespace flock2
