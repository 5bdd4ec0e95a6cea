#include "flock2/bullet/broadphase_neighbours.hpp"

#include <btBulletDynamicsCommon.h>
#include <omp.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "convert.hpp"
#include "flock2/bullet/flock.hpp"

namespace flock2 {
namespace {

// Bound on the distance between a bird's fat broadphase AABB centre and its centre of mass:
// the AABB spans the transforms of the previous and the current substep, so the centre is at
// most v dt / 2 away, plus symmetric margins. Allow 100 m/s [m/s] and 0.25 m.
constexpr double kAabbSlackSpeed = 100.0;
constexpr double kAabbSlackBase = 0.25;

// Edge of a block of birds that shares one broadphase query, and of the cells its candidates
// are binned into, as multiples of R. Larger blocks mean fewer candidates reported twice (a
// block reports about (1 + 2 R / edge)^3 candidates per bird it holds); smaller cells mean
// fewer candidates tested per bird. Measured at 10,000 birds (README, Performance).
constexpr double kBlockEdge = 4.0;
constexpr double kCellEdge = 0.5;

// Collects the birds of one flock whose broadphase AABB centre lies inside a box. Membership
// is looked up by the proxy's unique id and confirmed by the proxy's address, so the body
// itself is never touched.
struct BlockQuery final : btBroadphaseAabbCallback {
  const std::vector<std::int32_t>* bird_of_id = nullptr;           // unique id -> bird, or -1
  const std::vector<const btBroadphaseProxy*>* proxies = nullptr;  // bird -> its proxy
  btVector3 lo, hi;                      // prefilter box on the proxy's AABB centre [m]
  std::int8_t shift_x = 0, shift_z = 0;  // which periodic image this query is (-1, 0, +1)
  std::vector<BroadphaseNeighbourSearch::Candidate>* out = nullptr;

  bool process(const btBroadphaseProxy* proxy) override {
    if (proxy->m_collisionFilterGroup != kBirdGroup) return true;
    // Prefilter on the proxy's own AABB: a bird's fat AABB centre is within a few centimetres
    // of its centre of mass.
    const btVector3 c = 0.5f * (proxy->m_aabbMin + proxy->m_aabbMax);
    if (c.x() < lo.x() || c.y() < lo.y() || c.z() < lo.z() || c.x() > hi.x() || c.y() > hi.y() ||
        c.z() > hi.z()) {
      return true;
    }
    const int id = proxy->m_uniqueId;
    if (id < 0 || std::size_t(id) >= bird_of_id->size()) return true;
    const std::int32_t j = (*bird_of_id)[std::size_t(id)];
    if (j < 0 || (*proxies)[std::size_t(j)] != proxy) return true;
    out->push_back({j, shift_x, shift_z});
    return true;
  }
};

// The displacements (dx, dy, dz) from (px, py, pz) to the n points (x, y, z) through the
// nearest periodic image (PeriodicBox::wrapComponent per wrapped axis: length l, half length h,
// infinite for an axis that does not wrap) and their squared lengths d2 [m], [m^2]. A point
// reported through periodic image (sx, sz) counts only if that image is its nearest one;
// otherwise d2 is infinite (so a point reported through two images counts once). Written to
// vectorise.
void displacements(std::size_t n, const double* __restrict x, const double* __restrict y,
                   const double* __restrict z, const double* __restrict sx,
                   const double* __restrict sz, double px, double py, double pz, double lx,
                   double hx, double lz, double hz, double* __restrict dx, double* __restrict dy,
                   double* __restrict dz, double* __restrict d2) {
  for (std::size_t m = 0; m < n; ++m) {
    const double ax = x[m] - px;
    const double az = z[m] - pz;
    const double ay = y[m] - py;
    const double wx = lx * double(ax > hx) - lx * double(ax < -hx);
    const double wz = lz * double(az > hz) - lz * double(az < -hz);
    const double bx = ax - wx;
    const double bz = az - wz;
    dx[m] = bx;
    dy[m] = ay;
    dz[m] = bz;
    const double same = double(wx == sx[m]) * double(wz == sz[m]);
    d2[m] = same > 0 ? bx * bx + ay * ay + bz * bz : INFINITY;
  }
}

}  // namespace

BroadphaseNeighbourSearch::BroadphaseNeighbourSearch(btBroadphaseInterface& broadphase,
                                                     const NeighbourParams& params,
                                                     const PeriodicBox& box)
    : broadphase_(broadphase), params_(params), box_(box) {
  if (params.count_cap != 0 && params.count_cap < params.neighbours) {
    throw std::invalid_argument("count_cap must be 0 or at least neighbours");
  }
  if (params.neighbours < 0 || params.neighbours > kMaxNeighbours) {
    throw std::invalid_argument("neighbours must be in [0, 16]");
  }
  if (!(params.radius > 0)) throw std::invalid_argument("neighbour radius must be > 0 m");
  if ((box.wrap_x && box.lengthX() < 2 * params.radius + 1) ||
      (box.wrap_z && box.lengthZ() < 2 * params.radius + 1)) {
    throw std::invalid_argument("a wrapped world must be at least 2 R + 1 m long");
  }
  cos_half_fov_ = std::cos(0.5 * params.field_of_view);
  if (params.field_of_view >= 2 * M_PI) cos_half_fov_ = -1.0;
  block_ = kBlockEdge * params.radius;
  cell_ = kCellEdge * params.radius;
}

void BroadphaseNeighbourSearch::saveState(StateWriter& out) const {
  out.section("NBRS");
  out.putVector(first_radius_);
}

void BroadphaseNeighbourSearch::loadState(StateReader& in) {
  in.section("NBRS");
  in.getVector(first_radius_);
}

void BroadphaseNeighbourSearch::updateMembers(std::span<const btBroadphaseProxy* const> proxies) {
  if (proxies_.size() != proxies.size()) {  // set-up
    proxies_.assign(proxies.size(), nullptr);
    ids_.assign(proxies.size(), -1);
  }
  for (std::size_t j = 0; j < proxies.size(); ++j) {
    assert(proxies[j] != nullptr && "every bird must be in the world");
    // A re-added body may get a new proxy at the old one's address: compare the ids too.
    const int id = proxies[j]->m_uniqueId;
    if (proxies[j] == proxies_[j] && id == ids_[j]) continue;
    // A new bird, or a bird whose body was re-added: map its proxy's id to it.
    proxies_[j] = proxies[j];
    ids_[j] = id;
    if (id < 0) throw std::invalid_argument("a bird's broadphase proxy has a negative id");
    if (std::size_t(id) >= bird_of_id_.size()) bird_of_id_.resize(std::size_t(id) + 1, -1);
    bird_of_id_[std::size_t(id)] = std::int32_t(j);
  }
}

void BroadphaseNeighbourSearch::gatherBlock(const FlockSnapshot& s, const Vec3& lo, const Vec3& hi,
                                            double slack, Scratch& scratch) const {
  // One query around the block's birds grown by R and, where it crosses a wrapped face, one per
  // periodic image.
  scratch.reported.clear();
  const double r = params_.radius + 1e-3;  // a millimetre of slack on the box
  std::int8_t images_x[3] = {0, 0, 0}, images_z[3] = {0, 0, 0};
  int nx = 1, nz = 1;
  if (box_.wrap_x) {
    if (lo.x() - r < box_.min.x()) images_x[nx++] = 1;
    if (hi.x() + r > box_.max.x()) images_x[nx++] = -1;
  }
  if (box_.wrap_z) {
    if (lo.z() - r < box_.min.z()) images_z[nz++] = 1;
    if (hi.z() + r > box_.max.z()) images_z[nz++] = -1;
  }
  BlockQuery q;
  q.bird_of_id = &bird_of_id_;
  q.proxies = &proxies_;
  q.out = &scratch.reported;
  for (int a = 0; a < nx; ++a) {
    for (int b = 0; b < nz; ++b) {
      const Vec3 shift(images_x[a] * box_.lengthX(), 0, images_z[b] * box_.lengthZ());
      q.shift_x = images_x[a];
      q.shift_z = images_z[b];
      q.lo = detail::toBullet(lo + shift - Vec3::Constant(r + slack));
      q.hi = detail::toBullet(hi + shift + Vec3::Constant(r + slack));
      broadphase_.aabbTest(detail::toBullet(lo + shift - Vec3::Constant(r)),
                           detail::toBullet(hi + shift + Vec3::Constant(r)), q);
    }
  }
  // The visible-offset mean sums the candidates in the order they are binned, which is the
  // order the broadphase tree reported them in; a tree rebuilt from a checkpoint has another
  // shape, so that sum goes in bird order (docs/design.md, "Checkpoints and Bullet's hidden
  // state"). Everything else this search returns is independent of the order.
  if (params_.visible_offset) {
    std::sort(scratch.reported.begin(), scratch.reported.end(),
              [](const Candidate& a, const Candidate& b) {
                return std::tie(a.bird, a.shift_x, a.shift_z) <
                       std::tie(b.bird, b.shift_x, b.shift_z);
              });
  }
  // Bin them by cell over the block's box (positions moved back by the image they came
  // through), with a counting sort into packed arrays.
  scratch.origin = lo - Vec3::Constant(r);
  for (int a = 0; a < 3; ++a) {
    scratch.dims[a] = std::max(1, int(std::floor((hi[a] - lo[a] + 2 * r) / cell_)) + 1);
  }
  const std::size_t cells = std::size_t(scratch.dims[0]) * scratch.dims[1] * scratch.dims[2];
  const std::size_t n = scratch.reported.size();
  scratch.cell_start.assign(cells + 1, 0);
  scratch.cell_of.resize(n);
  for (std::size_t m = 0; m < n; ++m) {
    const Candidate& c = scratch.reported[m];
    const Vec3 f =
        s.position[c.bird] - Vec3(c.shift_x * box_.lengthX(), 0, c.shift_z * box_.lengthZ());
    const std::int32_t cell = cellIndex(scratch, f);
    scratch.cell_of[m] = cell;
    ++scratch.cell_start[std::size_t(cell) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) scratch.cell_start[c + 1] += scratch.cell_start[c];
  for (auto* v : {&scratch.x, &scratch.y, &scratch.z, &scratch.sx, &scratch.sz, &scratch.dx,
                  &scratch.dy, &scratch.dz, &scratch.d2}) {
    v->resize(n);
  }
  scratch.bird.resize(n);
  scratch.scanned_bird.resize(n);
  scratch.within.resize(n);
  scratch.fill.assign(scratch.cell_start.begin(), scratch.cell_start.end() - 1);
  for (std::size_t m = 0; m < n; ++m) {
    const Candidate& c = scratch.reported[m];
    const std::size_t at = std::size_t(scratch.fill[std::size_t(scratch.cell_of[m])]++);
    const Vec3& p = s.position[c.bird];
    scratch.x[at] = p.x();
    scratch.y[at] = p.y();
    scratch.z[at] = p.z();
    scratch.sx[at] = c.shift_x * box_.lengthX();
    scratch.sz[at] = c.shift_z * box_.lengthZ();
    scratch.bird[at] = c.bird;
  }
}

std::int32_t BroadphaseNeighbourSearch::cellIndex(const Scratch& scratch, const Vec3& p) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = std::clamp(int(std::floor((p[a] - scratch.origin[a]) / cell_)), 0, scratch.dims[a] - 1);
  }
  return std::int32_t((c[1] * scratch.dims[2] + c[2]) * scratch.dims[0] + c[0]);
}

int BroadphaseNeighbourSearch::scanBlock(const FlockSnapshot& s, std::int32_t i, double radius,
                                         Scratch& scratch, Neighbourhood& out) const {
  const Vec3& p = s.position[i];
  const Vec3 forward = s.orientation[i] * Vec3::UnitX();
  const double radius2 = radius * radius;
  // The cells that meet the bird's +-radius box (a micrometre wider, against rounding).
  int from[3], to[3];
  for (int a = 0; a < 3; ++a) {
    const double lo = (p[a] - radius - 1e-6 - scratch.origin[a]) / cell_;
    const double hi = (p[a] + radius + 1e-6 - scratch.origin[a]) / cell_;
    from[a] = std::clamp(int(std::floor(lo)), 0, scratch.dims[a] - 1);
    to[a] = std::clamp(int(std::floor(hi)), 0, scratch.dims[a] - 1);
  }
  // Displacements to the candidates of each row of cells (contiguous along x), packed.
  const double lx = box_.lengthX(), lz = box_.lengthZ();
  const double hx = box_.wrap_x ? 0.5 * lx : INFINITY, hz = box_.wrap_z ? 0.5 * lz : INFINITY;
  std::size_t scanned = 0;
  for (int cy = from[1]; cy <= to[1]; ++cy) {
    for (int cz = from[2]; cz <= to[2]; ++cz) {
      const std::size_t row = std::size_t(cy * scratch.dims[2] + cz) * scratch.dims[0];
      const std::size_t begin = std::size_t(scratch.cell_start[row + std::size_t(from[0])]);
      const std::size_t end = std::size_t(scratch.cell_start[row + std::size_t(to[0]) + 1]);
      if (begin == end) continue;
      displacements(end - begin, &scratch.x[begin], &scratch.y[begin], &scratch.z[begin],
                    &scratch.sx[begin], &scratch.sz[begin], p.x(), p.y(), p.z(), lx, hx, lz, hz,
                    &scratch.dx[scanned], &scratch.dy[scanned], &scratch.dz[scanned],
                    &scratch.d2[scanned]);
      std::copy(scratch.bird.begin() + std::ptrdiff_t(begin),
                scratch.bird.begin() + std::ptrdiff_t(end),
                scratch.scanned_bird.begin() + std::ptrdiff_t(scanned));
      scanned += end - begin;
    }
  }
  // The candidates within the radius, listed without a branch (which would mispredict).
  std::int32_t* within = scratch.within.data();
  const double* d2 = scratch.d2.data();
  std::size_t inside = 0;
  for (std::size_t m = 0; m < scanned; ++m) {
    within[inside] = std::int32_t(m);
    inside += d2[m] <= radius2;
  }
  // Then the exact visibility test on those.
  const int k = params_.neighbours;
  std::array<double, kMaxNeighbours> dist2;
  int count = 0;
  int visible = 0;
  Vec3 offset_sum = Vec3::Zero();
  for (std::size_t w = 0; w < inside; ++w) {
    const std::size_t m = std::size_t(within[w]);
    const std::int32_t j = scratch.scanned_bird[m];
    if (j == i) continue;
    const Vec3 d(scratch.dx[m], scratch.dy[m], scratch.dz[m]);
    if (!isVisible(forward, d, d2[m], radius2, cos_half_fov_)) continue;
    ++visible;
    if (params_.visible_offset) offset_sum += d;
    if (k > 0) insertNearest(out.nearest[i], dist2, count, k, j, d2[m]);
  }
  out.count[i] = std::int8_t(count);
  if (params_.visible_offset) {
    out.visible_offset[i] = visible > 0 ? Vec3(offset_sum / visible) : Vec3::Zero();
  }
  return visible;
}

void BroadphaseNeighbourSearch::search(const FlockSnapshot& s,
                                       std::span<const btBroadphaseProxy* const> proxies, double dt,
                                       Neighbourhood& out, int threads) {
  const std::int64_t n = std::int64_t(s.size());
  assert(proxies.size() == s.size());
  updateMembers(proxies);
  // Blocks: birds sorted by the block they are in (x fastest, then z, then y); each run of
  // equal keys is one block.
  if (keys_.size() != s.size()) {  // set-up
    keys_.resize(s.size());
    block_start_.resize(s.size() + 1);
  }
  if (first_radius_.size() != s.size()) {  // set-up (a checkpoint may have restored them)
    first_radius_.assign(s.size(), float(0.5 * params_.radius));
  }
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 c = (s.position[i] - box_.min) / block_;
    const auto cell = [](double v) { return std::uint64_t(std::clamp(v + 64.0, 0.0, 2047.0)); };
    const std::uint64_t key = (cell(c.y()) << 22) | (cell(c.z()) << 11) | cell(c.x());
    keys_[i] = (key << 32) | std::uint64_t(i);
  }
  std::sort(keys_.begin(), keys_.end());
  std::int64_t blocks = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    if (k == 0 || (keys_[k] >> 32) != (keys_[k - 1] >> 32))
      block_start_[blocks++] = std::int32_t(k);
  }
  block_start_[blocks] = std::int32_t(n);
  if (int(scratch_.size()) < threads) scratch_.resize(threads);  // set-up
  const int cap = params_.count_cap;
  const double full = params_.radius;
  const double slack = kAabbSlackBase + kAabbSlackSpeed * dt;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t b = 0; b < blocks; ++b) {
    Scratch& scratch = scratch_[omp_get_thread_num()];
    const std::int32_t begin = block_start_[b], end = block_start_[b + 1];
    const auto bird = [&](std::int32_t k) { return std::int32_t(keys_[k] & 0xffffffffu); };
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (std::int32_t k = begin; k < end; ++k) {
      lo = lo.cwiseMin(s.position[bird(k)]);
      hi = hi.cwiseMax(s.position[bird(k)]);
    }
    gatherBlock(s, lo, hi, slack, scratch);
    for (std::int32_t k = begin; k < end; ++k) {
      const std::int32_t i = bird(k);
      // With a cap, first the bird's own smaller radius: if it sees `cap` birds there, those
      // include its k nearest (cap >= k) and n_i >= cap, so the result is the full search's.
      float& first = first_radius_[i];
      if (cap > 0 && first < full) {
        const int visible = scanBlock(s, i, first, scratch, out);
        if (visible >= cap) {
          out.visible[i] = cap;
          first = std::max(0.2f * float(full), 0.99f * first);  // follows a rising density
          continue;
        }
      }
      const int visible = scanBlock(s, i, full, scratch, out);
      out.visible[i] = cap > 0 ? std::min(visible, cap) : visible;
      // The next first radius, from the density the full pass saw: where it expects 1.3 cap
      // birds (a margin against a miss), if that is well inside R; otherwise none.
      if (cap > 0) {
        const double expected = visible > 0 ? full * std::cbrt(1.3 * cap / visible) : full;
        first = float(std::max(0.2 * full, std::min(full, expected)));
        if (first > 0.9 * full) first = float(full);
      }
    }
  }
}

}  // namespace flock2
