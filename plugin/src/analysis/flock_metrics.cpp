#include "flock2/analysis/flock_metrics.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

#include "flock2/social/flock2_perception.hpp"

namespace flock2 {

FlockMeter::FlockMeter(const MetricsParams& params, const PeriodicBox& box)
    : params_(params), box_(box), cell_(std::max(params.search_radius, params.cluster_distance)) {}

// Uniform grid over the bounds with cells of the search radius; birds outside are clamped to
// the edge cells (distances are checked exactly, so that only costs candidates).
void FlockMeter::buildGrid(const FlockSnapshot& s) {
  const Vec3 span = box_.max - box_.min;
  nx_ = std::max(1, int(span.x() / cell_));
  ny_ = std::max(1, int(span.y() / cell_));
  nz_ = std::max(1, int(span.z() / cell_));
  const std::size_t n = s.size();
  cell_of_.resize(n);
  cell_start_.assign(std::size_t(nx_) * ny_ * nz_ + 1, 0);
  order_.resize(n);
  auto index = [&](double v, double lo, double len, int cells) {
    return std::clamp(int((v - lo) / len * cells), 0, cells - 1);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p = box_.wrapped(s.position[i]);
    const int cx = index(p.x(), box_.min.x(), span.x(), nx_);
    const int cy = index(p.y(), box_.min.y(), span.y(), ny_);
    const int cz = index(p.z(), box_.min.z(), span.z(), nz_);
    cell_of_[i] = (cy * nz_ + cz) * nx_ + cx;
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int>& fill = parent_;  // reused as a cursor before union-find needs it
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = int(i);
}

namespace {

// The distinct cells c-1, c, c+1 along one axis (periodic when `wrap`), into `out`; returns
// how many.
int adjacentCells(int c, int cells, bool wrap, int out[3]) {
  int k = 0;
  for (int d = -1; d <= 1; ++d) {
    int v = c + d;
    if (v < 0 || v >= cells) {
      if (!wrap) continue;
      v = (v + cells) % cells;
    }
    if (std::find(out, out + k, v) == out + k) out[k++] = v;
  }
  return k;
}

}  // namespace

template <class F>
void FlockMeter::forNear(const FlockSnapshot& s, std::size_t i, F&& visit) const {
  const int c = cell_of_[i];
  int xs[3], ys[3], zs[3];
  const int kx = adjacentCells(c % nx_, nx_, box_.wrap_x, xs);
  const int kz = adjacentCells((c / nx_) % nz_, nz_, box_.wrap_z, zs);
  const int ky = adjacentCells(c / (nx_ * nz_), ny_, false, ys);
  for (int a = 0; a < ky; ++a) {
    for (int b = 0; b < kz; ++b) {
      for (int e = 0; e < kx; ++e) {
        const int cell = (ys[a] * nz_ + zs[b]) * nx_ + xs[e];
        for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const int j = order_[k];
          if (std::size_t(j) != i) visit(j, box_.displacement(s.position[i], s.position[j]));
        }
      }
    }
  }
}

int FlockMeter::find(int i) {
  while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
  return i;
}

FlockMetrics FlockMeter::measure(const FlockSnapshot& s, std::span<const std::uint8_t> boundary) {
  FlockMetrics m;
  const std::size_t n = s.size();
  if (n == 0) return m;
  // Speed, polarization, heights, boundary fraction.
  Vec3 heading_sum = Vec3::Zero();
  m.min_height = std::numeric_limits<double>::infinity();
  m.max_height = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double v = s.velocity[i].norm();
    m.mean_speed += v;
    if (v > 0) heading_sum += s.velocity[i] / v;
    m.mean_height += s.position[i].y();
    m.min_height = std::min(m.min_height, s.position[i].y());
    m.max_height = std::max(m.max_height, s.position[i].y());
    if (!boundary.empty()) m.boundary_fraction += boundary[i];
  }
  m.mean_speed /= double(n);
  m.polarization = heading_sum.norm() / double(n);
  m.mean_height /= double(n);
  m.boundary_fraction /= double(n);

  // Nearest neighbours and cluster links from the grid.
  buildGrid(s);
  parent_.resize(n);
  size_.assign(n, 1);
  for (std::size_t i = 0; i < n; ++i) parent_[i] = int(i);
  nn_.assign(n, std::numeric_limits<double>::infinity());
  const double r2 = params_.search_radius * params_.search_radius;
  const double link2 = params_.cluster_distance * params_.cluster_distance;
  for (std::size_t i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    forNear(s, i, [&](int j, const Vec3& d) {
      const double d2 = d.squaredNorm();
      if (d2 <= r2) best = std::min(best, d2);
      if (d2 <= link2 && std::size_t(j) > i) {
        int a = find(int(i)), b = find(j);
        if (a != b) {
          if (size_[a] < size_[b]) std::swap(a, b);
          parent_[b] = a;
          size_[a] += size_[b];
        }
      }
    });
    nn_[i] = std::sqrt(best);
  }
  std::size_t isolated = 0, close = 0;
  double nn_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isinf(nn_[i])) {
      ++isolated;
      continue;
    }
    nn_sum += nn_[i];
    if (nn_[i] < params_.close_distance) ++close;
  }
  m.isolated_fraction = double(isolated) / double(n);
  m.close_fraction = double(close) / double(n);
  m.mean_nn_distance = isolated < n ? nn_sum / double(n - isolated) : 0.0;

  // Clusters: sizes, sub-flocks, the largest one's principal extents.
  int largest_root = 0, largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (find(int(i)) != int(i)) continue;
    if (size_[i] >= params_.min_subflock) ++m.subflocks;
    if (size_[i] > largest) largest = size_[i], largest_root = int(i);
  }
  m.largest_cluster_fraction = double(largest) / double(n);
  std::vector<Vec3> members;
  members.reserve(std::size_t(largest));
  for (std::size_t i = 0; i < n; ++i) {
    if (find(int(i)) == largest_root) members.push_back(s.position[i]);
  }
  const Vec3 c = flockCentroid(members, box_);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : members) {
    const Vec3 d = box_.displacement(c, p);
    cov += d * d.transpose();
  }
  cov /= double(members.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  for (int k = 0; k < 3; ++k) {
    m.extent[k] = 2.0 * std::sqrt(5.0 * std::max(0.0, eig.eigenvalues()[2 - k]));
  }
  return m;
}

}  // namespace flock2
