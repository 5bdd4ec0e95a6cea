#include "flock2/bullet/broadphase_neighbours.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "convert.hpp"
#include "flock2/bullet/flock.hpp"

namespace flock2 {
namespace {

// Bound on the distance between a bird's fat broadphase AABB centre and its centre of mass:
// the AABB spans the transforms of the previous and the current substep, so the centre is at
// most v dt / 2 away, plus symmetric margins. Allow 100 m/s [m/s] and 0.25 m.
constexpr double kAabbSlackSpeed = 100.0;
constexpr double kAabbSlackBase = 0.25;

// Collects the neighbours of one bird from the proxies aabbTest reports.
struct BirdQuery final : btBroadphaseAabbCallback {
  const FlockSnapshot* snapshot;
  const PeriodicBox* box;
  const void* tag;
  std::int32_t self;
  Vec3 position, forward;
  double radius2, cos_half_fov;
  int k;
  std::array<std::int32_t, kMaxNeighbours>* list;
  std::array<double, kMaxNeighbours> dist2;
  int count = 0;
  std::int32_t visible = 0;

  double reject2;  // candidates whose AABB centre is farther than this squared [m^2] are skipped
  Vec3 image;      // the query box centre (the bird or one of its periodic images)

  bool process(const btBroadphaseProxy* proxy) override {
    if (proxy->m_collisionFilterGroup != kBirdGroup) return true;
    // Prefilter on the proxy's own AABB, before touching the body: a bird's fat AABB centre is
    // within a few centimetres of its centre of mass.
    const btVector3 c = 0.5f * (proxy->m_aabbMin + proxy->m_aabbMax);
    const double cx = c.x() - image.x(), cy = c.y() - image.y(), cz = c.z() - image.z();
    if (cx * cx + cy * cy + cz * cz > reject2) return true;
    const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    if (object->getUserPointer() != tag) return true;
    const std::int32_t j = object->getUserIndex();
    if (j == self) return true;
    const Vec3 d = box->displacement(position, snapshot->position[j]);
    const double d2 = d.squaredNorm();
    if (!isVisible(forward, d, d2, radius2, cos_half_fov)) return true;
    ++visible;
    if (k > 0) insertNearest(*list, dist2, count, k, j, d2);
    return true;
  }
};

}  // namespace

BroadphaseNeighbourSearch::BroadphaseNeighbourSearch(btBroadphaseInterface& broadphase,
                                                     const void* flock_tag,
                                                     const NeighbourParams& params,
                                                     const PeriodicBox& box)
    : broadphase_(broadphase), tag_(flock_tag), params_(params), box_(box) {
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
  radius2_ = params.radius * params.radius;
  cos_half_fov_ = std::cos(0.5 * params.field_of_view);
  if (params.field_of_view >= 2 * M_PI) cos_half_fov_ = -1.0;
}

void BroadphaseNeighbourSearch::search(const FlockSnapshot& s, double dt, Neighbourhood& out,
                                       int threads) {
  const std::int64_t n = std::int64_t(s.size());
  // Query order: birds sorted by the R-sized grid cell they are in (x fastest, then z, then y).
  if (keys_.size() != s.size()) keys_.resize(s.size()), order_.resize(s.size());  // set-up
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 c = (s.position[i] - box_.min) / params_.radius;
    const auto cell = [](double v) { return std::uint64_t(std::clamp(v + 64.0, 0.0, 2047.0)); };
    const std::uint64_t key = (cell(c.y()) << 22) | (cell(c.z()) << 11) | cell(c.x());
    keys_[i] = (key << 32) | std::uint64_t(i);
  }
  std::sort(keys_.begin(), keys_.end());
  for (std::int64_t k = 0; k < n; ++k) order_[k] = std::int32_t(keys_[k] & 0xffffffffu);
  if (first_radius_.size() != s.size()) first_radius_.assign(s.size(), float(0.5 * params_.radius));
  const int cap = params_.count_cap;
  const double slack = kAabbSlackBase + kAabbSlackSpeed * dt;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::int64_t i = order_[k];
    BirdQuery q;
    q.snapshot = &s;
    q.box = &box_;
    q.tag = tag_;
    q.self = std::int32_t(i);
    q.position = s.position[i];
    q.forward = s.orientation[i] * Vec3::UnitX();
    q.cos_half_fov = cos_half_fov_;
    q.k = params_.neighbours;
    q.list = &out.nearest[i];
    // One pass of queries of half-size `radius` around the bird and, near wrapped faces, its
    // periodic images.
    auto pass = [&](double radius) {
      q.count = 0;
      q.visible = 0;
      q.radius2 = radius * radius;
      q.reject2 = (radius + slack) * (radius + slack);
      const double r = radius + 1e-3;  // a millimetre of slack on the box
      const Vec3& p = q.position;
      double shifts_x[2] = {0, 0}, shifts_z[2] = {0, 0};
      int nx = 1, nz = 1;
      if (box_.wrap_x) {
        if (p.x() - r < box_.min.x()) shifts_x[nx++] = box_.lengthX();
        else if (p.x() + r > box_.max.x()) shifts_x[nx++] = -box_.lengthX();
      }
      if (box_.wrap_z) {
        if (p.z() - r < box_.min.z()) shifts_z[nz++] = box_.lengthZ();
        else if (p.z() + r > box_.max.z()) shifts_z[nz++] = -box_.lengthZ();
      }
      for (int a = 0; a < nx; ++a) {
        for (int b = 0; b < nz; ++b) {
          const Vec3 c = p + Vec3(shifts_x[a], 0, shifts_z[b]);
          q.image = c;
          broadphase_.aabbTest(detail::toBullet(c - Vec3::Constant(r)),
                               detail::toBullet(c + Vec3::Constant(r)), q);
        }
      }
    };
    // With a cap: try the bird's first radius; if it sees `cap` birds there, those include its
    // k nearest (cap >= k) and n_i >= cap, so the result equals the full query's. The first
    // radius shrinks after a success and grows after a miss (deterministic per bird).
    bool done = false;
    float& first = first_radius_[i];
    if (cap > 0 && first < params_.radius) {
      pass(first);
      done = q.visible >= cap;
      first = done ? std::max(0.2f * float(params_.radius), 0.95f * first)
                   : std::min(float(params_.radius), 1.25f * first);
    }
    if (!done) pass(params_.radius);
    out.count[i] = std::int8_t(q.count);
    out.visible[i] = cap > 0 ? std::min(q.visible, cap) : q.visible;
  }
}

}  // namespace flock2
