#pragma once
// Neighbour search through Bullet's own broadphase (notes/bullet-notes.md section 3).

#include <cstdint>
#include <vector>

#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/neighbours/neighbourhood.hpp"
#include "flock2/neighbours/periodic_box.hpp"

class btBroadphaseInterface;

namespace flock2 {

/// Finds, for every bird of one flock, its k nearest visible birds and n_i, with
/// btBroadphaseInterface::aabbTest over a +-R box (plus its periodic images near wrapped faces).
/// aabbTest returns a superset and ignores collision filters, so candidates are filtered by
/// group (kBirdGroup), flock (the body's user pointer), then by exact distance and field of view
/// (isVisible). Birds carry their flock index in the body's user index.
///
/// Contract: search() only reads the broadphase; it may run on several threads while nothing
/// modifies the tree (safe for btDbvtBroadphase, whose aabbTest uses a stack-local traversal
/// stack). Inside a pre-tick callback that holds: the tree is updated later in the substep.
class BroadphaseNeighbourSearch {
 public:
  /// `flock_tag` is the user pointer every bird of the flock carries. The box must be at least
  /// 2R + 1 m long along each wrapped axis. Throws std::invalid_argument otherwise, or when
  /// params.neighbours is outside [0, kMaxNeighbours] or the radius is not positive.
  BroadphaseNeighbourSearch(btBroadphaseInterface& broadphase, const void* flock_tag,
                            const NeighbourParams& params, const PeriodicBox& box);

  /// Fills `out` (sized for the snapshot) for every bird, on up to `threads` threads; `dt` is
  /// the substep the birds' broadphase AABBs were last updated over [s]. Queries
  /// are issued in the order of an R-sized grid over the birds (neighbouring queries then touch
  /// the same tree nodes; notes/bullet-notes.md 3.4); each bird's result is independent of it.
  void search(const FlockSnapshot& snapshot, double dt, Neighbourhood& out, int threads);

  const NeighbourParams& params() const { return params_; }

 private:
  btBroadphaseInterface& broadphase_;
  const void* tag_;
  NeighbourParams params_;
  PeriodicBox box_;
  double radius2_;
  double cos_half_fov_;
  std::vector<std::uint64_t> keys_;   // scratch: (grid cell << 32 | bird) per bird
  std::vector<std::int32_t> order_;   // scratch: query order
  std::vector<float> first_radius_;   // per bird: radius of the capped first query [m]
};

}  // namespace flock2
