// One row of series.csv: the flock's metrics, then the columns of the scene's flocks, obstacles
// and predators (worldSeriesColumns). Each column group declares its names beside the code that
// fills them.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "flock2/analysis/flock_shape.hpp"
#include "flock2/social/flock2_perception.hpp"
#include "series_row.hpp"

namespace flock2 {
namespace {

// The flock's own metrics: one column per FlockMetrics value.
struct MetricColumn {
  const char* name;
  double (*value)(const FlockMetrics&);
};
constexpr MetricColumn kMetricColumns[] = {
    {"mean_speed_mps", [](const FlockMetrics& m) { return m.mean_speed; }},
    {"polarization", [](const FlockMetrics& m) { return m.polarization; }},
    {"largest_cluster_fraction", [](const FlockMetrics& m) { return m.largest_cluster_fraction; }},
    {"subflocks", [](const FlockMetrics& m) { return double(m.subflocks); }},
    {"mean_nn_distance_m", [](const FlockMetrics& m) { return m.mean_nn_distance; }},
    {"close_fraction", [](const FlockMetrics& m) { return m.close_fraction; }},
    {"isolated_fraction", [](const FlockMetrics& m) { return m.isolated_fraction; }},
    {"extent1_m", [](const FlockMetrics& m) { return m.extent[0]; }},
    {"extent2_m", [](const FlockMetrics& m) { return m.extent[1]; }},
    {"extent3_m", [](const FlockMetrics& m) { return m.extent[2]; }},
    {"extent_ratio_21", [](const FlockMetrics& m) { return m.ratio21(); }},
    {"extent_ratio_31", [](const FlockMetrics& m) { return m.ratio31(); }},
    {"boundary_fraction", [](const FlockMetrics& m) { return m.boundary_fraction; }},
    {"mean_height_m", [](const FlockMetrics& m) { return m.mean_height; }},
    {"min_height_m", [](const FlockMetrics& m) { return m.min_height; }},
    {"max_height_m", [](const FlockMetrics& m) { return m.max_height; }},
};

// Two or more [[flock]] entries (the collision experiment): mixing, overlap, heading changes.
class CollisionColumns final : public SeriesColumnGroup {
 public:
  static void names(const Scene& scene, std::vector<std::string>& out) {
    if (scene.flocks.size() < 2) return;
    out.insert(out.end(), {"mixing_fraction", "overlap_m"});
    for (std::size_t k = 0; k < scene.flocks.size(); ++k)
      out.push_back("heading_change_" + std::to_string(k) + "_deg");
  }

  explicit CollisionColumns(const RunContext& run) : box_(run.scene.periodicBox()) {
    // Each bird's spawn group, each group's mean velocity at the start, and the approach axis
    // from group 0's centroid to group 1's.
    const Scene& scene = run.scene;
    for (std::size_t k = 0; k < scene.flocks.size(); ++k)
      group_.insert(group_.end(), std::size_t(scene.flocks[k].count), int(k));
    start_velocity_.assign(scene.flocks.size(), Vec3::Zero());
    group_velocity_.resize(scene.flocks.size());
    const FlockSnapshot& s0 = run.state(0);
    std::vector<Vec3> c0, c1;
    for (std::size_t i = 0; i < s0.size(); ++i) {
      start_velocity_[std::size_t(group_[i])] += s0.velocity[i];
      if (group_[i] == 0) c0.push_back(s0.position[i]);
      if (group_[i] == 1) c1.push_back(s0.position[i]);
    }
    axis_origin_ = flockCentroid(c0, box_);
    const Vec3 d = box_.displacement(axis_origin_, flockCentroid(c1, box_));
    if (d.norm() > 0) approach_axis_ = d.normalized();
  }

  void fill(const RunContext& run, const FlockSnapshot& state, bool perceived,
            std::vector<double>& row) override {
    // Mixing: the share of each bird's nearest visible neighbours from another group.
    const Neighbourhood& nb = run.flock.neighbourhood();
    double mixing = 0;
    long seen = 0;
    for (std::size_t i = 0; perceived && i < state.size() && nb.size(); ++i) {
      if (nb.count[i] == 0) continue;
      int other = 0;
      for (int m = 0; m < nb.count[i]; ++m)
        other += group_[std::size_t(nb.nearest[i][m])] != group_[i];
      mixing += double(other) / nb.count[i], ++seen;
    }
    // Overlap along the approach axis: group 0's 95th percentile past group 1's 5th [m].
    along0_.clear(), along1_.clear();
    std::fill(group_velocity_.begin(), group_velocity_.end(), Vec3::Zero());
    for (std::size_t i = 0; i < state.size(); ++i) {
      const double a = box_.displacement(axis_origin_, state.position[i]).dot(approach_axis_);
      if (group_[i] == 0) along0_.push_back(a);
      if (group_[i] == 1) along1_.push_back(a);
      group_velocity_[std::size_t(group_[i])] += state.velocity[i];
    }
    auto percentile = [](std::vector<double>& x, double f) {
      const auto k = x.begin() + std::ptrdiff_t(f * double(x.size() - 1));
      std::nth_element(x.begin(), k, x.end());
      return *k;
    };
    row.push_back(seen ? mixing / double(seen) : 0.0);
    row.push_back(std::max(0.0, percentile(along0_, 0.95) - percentile(along1_, 0.05)));
    for (std::size_t k = 0; k < group_velocity_.size(); ++k)
      row.push_back(angleDeg(start_velocity_[k], group_velocity_[k]));
  }

 private:
  PeriodicBox box_;
  std::vector<int> group_;
  std::vector<Vec3> start_velocity_, group_velocity_;
  Vec3 axis_origin_ = Vec3::Zero(), approach_axis_ = Vec3::UnitZ();
  std::vector<double> along0_, along1_;
};

// [[obstacle]] entries: contacts, the closest surface, birds that see an obstacle.
class ObstacleColumns final : public SeriesColumnGroup {
 public:
  static void names(const Scene& scene, std::vector<std::string>& out) {
    if (scene.obstacles.empty()) return;
    out.insert(out.end(), {"obstacle_collisions", "ground_collisions", "touching_obstacles",
                           "closest_obstacle_m", "seeing_obstacle_fraction"});
  }
  void fill(const RunContext& run, const FlockSnapshot& state, bool perceived,
            std::vector<double>& row) override {
    const double reach = run.scene.avoidance.look_ahead;
    double closest = reach;
    for (std::size_t i = 0; i < state.size(); ++i) {
      closest =
          std::min(closest, run.instance.obstacles().surfaceDistance(state.position[i], closest));
    }
    long seeing = 0;
    if (perceived) {
      for (double d : run.instance.avoidance()->sightDistance()) seeing += d < reach;
    }
    const double n = double(std::max<std::size_t>(1, state.size()));
    row.insert(row.end(), {double(run.contacts->obstacleCollisions()),
                           double(run.contacts->groundCollisions()),
                           double(run.contacts->touchingObstacles()), closest, double(seeing) / n});
  }
};

// [[predator]] entries: distance, catches, strikes, chases, reactions, turning by distance.
class PredatorColumns final : public SeriesColumnGroup {
 public:
  static void names(const Scene& scene, std::vector<std::string>& out) {
    if (scene.predators.empty()) return;
    out.insert(out.end(),
               {"predator_distance_m", "catches", "strikes", "predators_chasing",
                "reacting_fraction", "alpha_near_radps2", "alpha_mid_radps2", "alpha_far_radps2"});
  }
  void fill(const RunContext& run, const FlockSnapshot& state, bool perceived,
            std::vector<double>& row) override {
    const PeriodicBox box = run.scene.periodicBox();
    const Hunter& hunter = *run.instance.hunter();
    run.instance.predators()->readState(predators_);
    double nearest = std::numeric_limits<double>::infinity();
    long chasing = 0;
    for (std::size_t k = 0; k < predators_.size(); ++k) {
      for (const Vec3& p : state.position)
        nearest = std::min(nearest, box.displacement(predators_.position[k], p).norm());
      const HuntState hs = hunter.state(k);
      chasing += hs == HuntState::kChase || hs == HuntState::kStrike;
    }
    long reacting = 0;
    if (perceived) {
      for (std::uint8_t r : run.instance.escape()->reacting()) reacting += r;
    }
    // Turning by distance from the nearest predator: within D, D-2D, beyond 2D. A wave that
    // spreads shows as turning that rises in the outer bands after it rises near a strike.
    const double D = run.scene.escape.detection_radius;
    double alpha[3] = {0, 0, 0};
    long count[3] = {0, 0, 0};
    for (std::size_t i = 0; perceived && i < state.size(); ++i) {
      double d = std::numeric_limits<double>::infinity();
      for (const Vec3& p : predators_.position)
        d = std::min(d, box.displacement(state.position[i], p).norm());
      const int band = d < D ? 0 : d < 2 * D ? 1 : 2;
      alpha[band] += run.flock.telemetry(i).angular_acceleration.norm();
      ++count[band];
    }
    const double n = double(std::max<std::size_t>(1, state.size()));
    row.insert(row.end(),
               {nearest, double(hunter.catches().size()), double(hunter.strikes()), double(chasing),
                double(reacting) / n, count[0] ? alpha[0] / double(count[0]) : 0.0,
                count[1] ? alpha[1] / double(count[1]) : 0.0,
                count[2] ? alpha[2] / double(count[2]) : 0.0});
  }

 private:
  FlockSnapshot predators_;
};

}  // namespace

SeriesRow::SeriesRow(const RunContext& run)
    : meter_(metricsParams(run.scene), run.scene.periodicBox()) {
  columns_ = seriesColumns();
  const std::vector<std::string> world = worldSeriesColumns(run.scene);
  columns_.insert(columns_.end(), world.begin(), world.end());
  if (run.scene.flocks.size() >= 2) groups_.push_back(std::make_unique<CollisionColumns>(run));
  if (!run.scene.obstacles.empty()) groups_.push_back(std::make_unique<ObstacleColumns>());
  if (!run.scene.predators.empty()) groups_.push_back(std::make_unique<PredatorColumns>());
  row_.reserve(columns_.size());
}

SeriesRow::~SeriesRow() = default;

FlockMetrics SeriesRow::measure(const RunContext& run, long step) {
  const FlockSnapshot& state = run.state(step);
  const bool perceived = step > 0;
  const FlockMetrics metrics = meter_.measure(
      state, perceived ? run.instance.boundaryActive() : std::span<const std::uint8_t>{});
  row_.clear();
  row_.push_back(step * run.dt);
  for (const MetricColumn& c : kMetricColumns) row_.push_back(c.value(metrics));
  for (auto& g : groups_) g->fill(run, state, perceived, row_);
  return metrics;
}

MetricsParams SeriesRow::metricsParams(const Scene& scene) {
  MetricsParams mp;
  mp.cluster_distance = scene.output.cluster_distance;
  mp.min_subflock = int(scene.output.min_subflock);
  mp.close_distance = scene.output.close_distance;
  mp.search_radius = scene.radius;
  return mp;
}

const std::vector<std::string>& seriesColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"time_s"};
    for (const MetricColumn& m : kMetricColumns) c.emplace_back(m.name);
    return c;
  }();
  return columns;
}

std::vector<std::string> worldSeriesColumns(const Scene& scene) {
  std::vector<std::string> columns;
  CollisionColumns::names(scene, columns);
  ObstacleColumns::names(scene, columns);
  PredatorColumns::names(scene, columns);
  return columns;
}

}  // namespace flock2
