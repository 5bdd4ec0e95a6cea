#pragma once
// Who each bird sees: its nearest visible neighbours and the count of visible birds in range.

#include <array>
#include <cstdint>
#include <vector>

#include "flock2/flight/body_state.hpp"
#include "flock2/neighbours/periodic_box.hpp"

namespace flock2 {

/// What a bird can see (paper sections 2.4-2.5; docs/design.md, "Perception").
struct NeighbourParams {
  int neighbours = 7;    ///< N_topo, topological neighbours used by the social terms, Appendix A
  double radius = 10.0;  ///< R [m], visual support radius, section 3
  double field_of_view = 290.0 * 3.14159265358979323846 / 180.0;  ///< fov [rad], full cone, App. A
  /// Count visible birds only up to this many (0 = count them all). The boundary term needs n_i
  /// only up to B, so Flock2 scenes set max(B, neighbours): a bird that sees that many inside a
  /// smaller radius is then found without the full +-R query, with the same result.
  int count_cap = 0;
  /// Also keep each bird's mean offset to its visible birds (Neighbourhood::visible_offset),
  /// which only the boundary term's "visible" centroid reads; off, the array stays zero.
  bool visible_offset = false;
};

/// The most neighbours a bird may track (NeighbourParams::neighbours <= kMaxNeighbours).
inline constexpr int kMaxNeighbours = 16;

/// Per-bird results of a neighbour search, contiguous arrays indexed by bird.
struct Neighbourhood {
  /// Up to kMaxNeighbours nearest visible birds of bird i, nearest first (ties by index).
  std::vector<std::array<std::int32_t, kMaxNeighbours>> nearest;
  std::vector<std::int8_t> count;  ///< how many entries of nearest[i] are valid
  /// n_i: visible birds within R (all of them, not just k), or count_cap if that is smaller.
  std::vector<std::int32_t> visible;
  /// Mean displacement from bird i to the birds it sees within R [m] (zero if none, or when
  /// NeighbourParams::visible_offset is off). Complete
  /// whenever visible[i] < count_cap (the search did not stop early); otherwise the mean over
  /// the birds of the smaller radius that reached the cap.
  std::vector<Vec3> visible_offset;

  std::size_t size() const { return count.size(); }
  /// Set-up only: sizes the arrays for `n` birds.
  void resize(std::size_t n) {
    nearest.resize(n);
    count.assign(n, 0);
    visible.assign(n, 0);
    visible_offset.assign(n, Vec3::Zero());
  }
};

/// Visibility rule shared by every search: bird j at displacement `d` (|d|^2 = `d2`) from bird i
/// is visible iff d2 <= R^2 and the angle between i's forward axis and d is at most fov/2
/// (forward . d >= cos(fov/2) |d|). Both boundaries are inclusive; a bird at the same point
/// counts as visible.
inline bool isVisible(const Vec3& forward, const Vec3& d, double d2, double radius2,
                      double cos_half_fov) {
  return d2 <= radius2 && forward.dot(d) >= cos_half_fov * std::sqrt(d2);
}

/// Inserts candidate `j` at squared distance `d2` into the sorted list `list` of `count`
/// entries with distances `dist2`, keeping the `k` nearest (ties broken by smaller index).
inline void insertNearest(std::array<std::int32_t, kMaxNeighbours>& list,
                          std::array<double, kMaxNeighbours>& dist2, int& count, int k,
                          std::int32_t j, double d2) {
  int pos = count;
  while (pos > 0 && (dist2[pos - 1] > d2 || (dist2[pos - 1] == d2 && list[pos - 1] > j))) --pos;
  if (pos >= k) return;
  const int last = count < k ? count : k - 1;
  for (int m = last; m > pos; --m) {
    list[m] = list[m - 1];
    dist2[m] = dist2[m - 1];
  }
  list[pos] = j;
  dist2[pos] = d2;
  if (count < k) ++count;
}

}  // namespace flock2
