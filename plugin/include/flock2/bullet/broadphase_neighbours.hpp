#pragma once
// Neighbour search through Bullet's own broadphase (docs/design.md, "Bullet rules" and
// "Measured facts about Bullet 3.24").

#include <cstdint>
#include <span>
#include <vector>

#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/io/state_stream.hpp"
#include "flock2/neighbours/neighbourhood.hpp"
#include "flock2/neighbours/periodic_box.hpp"

class btBroadphaseInterface;
struct btBroadphaseProxy;

namespace flock2 {

/// Finds, for every bird of one flock, its k nearest visible birds and n_i, with
/// btBroadphaseInterface::aabbTest: one query per grid cell of birds over the cell's birds'
/// bounds grown by R (plus its periodic images near wrapped faces). aabbTest returns a
/// superset and ignores collision filters, so candidates are filtered by
/// group (kBirdGroup), flock (the proxy, mapped to its bird by its unique id), then by exact
/// distance and field of view (isVisible).
///
/// Contract: search() only reads the broadphase; it may run on several threads while nothing
/// modifies the tree (safe for btDbvtBroadphase, whose aabbTest uses a stack-local traversal
/// stack). Inside a pre-tick callback that holds: the tree is updated later in the substep.
class BroadphaseNeighbourSearch {
 public:
  /// The box must be at least 2R + 1 m long along each wrapped axis. Throws
  /// std::invalid_argument otherwise, or when params.neighbours is outside [0, kMaxNeighbours]
  /// or the radius is not positive.
  BroadphaseNeighbourSearch(btBroadphaseInterface& broadphase, const NeighbourParams& params,
                            const PeriodicBox& box);

  /// Fills `out` (sized for the snapshot) for every bird, on up to `threads` threads; `dt` is
  /// the substep the birds' broadphase AABBs were last updated over [s]. The birds are grouped
  /// in blocks of 4 R; one aabbTest around each block's birds, grown by R, gives the candidates
  /// of all of them, which are binned in R/2 cells and tested exactly from packed positions.
  /// Each bird's result is independent of the binning, the query order and the thread count.
  /// `proxies[i]` is bird i's broadphase proxy (its body's getBroadphaseHandle()); candidates
  /// are recognised by it, without touching their bodies.
  void search(const FlockSnapshot& snapshot, std::span<const btBroadphaseProxy* const> proxies,
              double dt, Neighbourhood& out, int threads);

  const NeighbourParams& params() const { return params_; }

  /// A bird one block query reported, and the periodic image (-1, 0, +1 lengths along x and
  /// z) it was reported through.
  struct Candidate {
    std::int32_t bird;
    std::int8_t shift_x, shift_z;
  };

  /// Checkpoints: the per-bird radius of the capped first pass, which follows the density the
  /// bird saw in earlier substeps.
  void saveState(StateWriter& out) const;
  /// See saveState().
  void loadState(StateReader& in);

 private:
  // Maps the proxies' unique ids to birds for those that changed since the last search.
  void updateMembers(std::span<const btBroadphaseProxy* const> proxies);

  // Per-thread working space of one block; grows to the largest block seen, then stays.
  struct Scratch {
    std::vector<Candidate> reported;         // what the block's queries reported
    std::vector<std::int32_t> cell_of;       // per reported candidate: its cell
    Vec3 origin = Vec3::Zero();              // the cell grid's corner [m]
    int dims[3] = {1, 1, 1};                 // cells along x, y, z
    std::vector<std::int32_t> cell_start;    // first packed candidate of each cell, then the end
    std::vector<std::int32_t> fill;          // counting-sort cursor per cell
    std::vector<double> x, y, z;             // packed candidate positions [m], by cell
    std::vector<double> sx, sz;              // the image shift they were reported through [m]
    std::vector<std::int32_t> bird;          // packed candidate birds
    std::vector<double> dx, dy, dz, d2;      // one bird's displacements to them [m], [m^2]
    std::vector<std::int32_t> within;        // which of those are within the radius
    std::vector<std::int32_t> scanned_bird;  // the birds one bird scans, packed like dx
  };

  // Queries the broadphase around [lo, hi] grown by R (and its periodic images) and bins the
  // flock's birds it reports into scratch's cells.
  void gatherBlock(const FlockSnapshot& s, const Vec3& lo, const Vec3& hi, double slack,
                   Scratch& scratch) const;
  // The cell of scratch's grid that holds point p (clamped to the grid).
  std::int32_t cellIndex(const Scratch& scratch, const Vec3& p) const;
  // Bird i's nearest visible birds within `radius` among the block's candidates into
  // out.nearest[i] and out.count[i]; returns how many it sees within `radius`.
  int scanBlock(const FlockSnapshot& s, std::int32_t i, double radius, Scratch& scratch,
                Neighbourhood& out) const;

  btBroadphaseInterface& broadphase_;
  NeighbourParams params_;
  PeriodicBox box_;
  double cos_half_fov_;
  double block_;                           // block edge [m]
  double cell_;                            // cell edge [m]
  std::vector<std::uint64_t> keys_;        // (block << 32 | bird) per bird, sorted
  std::vector<std::int32_t> block_start_;  // first entry of keys_ of each block, then the end
  std::vector<float> first_radius_;        // per bird: radius of the capped first pass [m]
  std::vector<Scratch> scratch_;           // one per thread
  std::vector<const btBroadphaseProxy*> proxies_;  // bird -> its proxy, as last seen
  std::vector<int> ids_;                           // bird -> its proxy's unique id
  std::vector<std::int32_t> bird_of_id_;           // proxy unique id -> bird, or -1
};

}  // namespace flock2
