#include "flock2/run/scene_run.hpp"

#include <btBulletDynamicsCommon.h>

#include <cassert>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "flock2/analysis/energy.hpp"
#include "flock2/analysis/field_observables.hpp"
#include "flock2/analysis/flock_shape.hpp"
#include "flock2/analysis/spectrum.hpp"
#include "flock2/bullet/parallel_world.hpp"
#include "flock2/io/csv_writer.hpp"
#include "flock2/render/offscreen_context.hpp"
#include "flock2/render/scene_renderer.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/world/contact_counter.hpp"

namespace flock2 {

const std::vector<std::string>& seriesColumns() {
  static const std::vector<std::string> columns = {
      "time_s",          "mean_speed_mps",     "polarization",   "largest_cluster_fraction",
      "subflocks",       "mean_nn_distance_m", "close_fraction", "isolated_fraction",
      "extent1_m",       "extent2_m",          "extent3_m",      "extent_ratio_21",
      "extent_ratio_31", "boundary_fraction",  "mean_height_m",  "min_height_m",
      "max_height_m"};
  return columns;
}

const std::vector<std::string>& summaryColumns() {
  static const std::vector<std::string> columns = {"seed",
                                                   "birds",
                                                   "steps",
                                                   "spectral_events",
                                                   "event_energy",
                                                   "low_band_energy",
                                                   "high_band_energy",
                                                   "mean_speed_mps",
                                                   "polarization",
                                                   "largest_cluster_fraction",
                                                   "subflocks",
                                                   "mean_nn_distance_m",
                                                   "extent_ratio_21",
                                                   "extent_ratio_31",
                                                   "boundary_fraction",
                                                   "P_mech_W",
                                                   "P_turn_W",
                                                   "induced_turn_W",
                                                   "obstacle_collisions",
                                                   "catches",
                                                   "wall_s"};
  return columns;
}

std::vector<std::string> worldSeriesColumns(const Scene& scene) {
  std::vector<std::string> columns;
  if (scene.flocks.size() >= 2) {
    columns.insert(columns.end(), {"mixing_fraction", "overlap_m"});
    for (std::size_t k = 0; k < scene.flocks.size(); ++k) {
      columns.push_back("heading_change_" + std::to_string(k) + "_deg");
    }
  }
  if (!scene.obstacles.empty()) {
    columns.insert(columns.end(), {"obstacle_collisions", "ground_collisions", "touching_obstacles",
                                   "closest_obstacle_m", "seeing_obstacle_fraction"});
  }
  if (!scene.predators.empty()) {
    columns.insert(columns.end(), {"predator_distance_m", "catches", "strikes", "predators_chasing",
                                   "reacting_fraction", "alpha_near_radps2", "alpha_mid_radps2",
                                   "alpha_far_radps2"});
  }
  return columns;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Writes `text` to `path` through a temporary name, so the file is whole or absent.
void writeText(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
  }
  std::filesystem::rename(partial, path);
}

}  // namespace

RunResult runScene(const Scene& scene, const RunOptions& options) {
  const auto start = Clock::now();
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) {
    throw std::runtime_error(options.out_dir.string() + ": cannot create the output folder (" +
                             ec.message() + ")");
  }
  writeText(options.out_dir / "scene.toml", resolvedSceneToml(scene));

  struct MarginScope {  // sets gDbvtMargin for the run, restores it on the way out
    btScalar saved = gDbvtMargin;
    explicit MarginScope(double m) { gDbvtMargin = btScalar(m); }
    ~MarginScope() { gDbvtMargin = saved; }
  } margin(options.dbvt_margin);
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  ParallelDynamicsWorld world(&dispatcher, &broadphase, &solver, &config,
                              std::max(1, options.threads));
  world.setGravity(btVector3(0, btScalar(-scene.world.gravity), 0));  // birds apply their own
  std::unique_ptr<SceneInstance> instance = addSceneToWorld(world, scene, options.threads);
  Flock& flock = instance->flock();

  MetricsParams mp;
  mp.cluster_distance = scene.output.cluster_distance;
  mp.min_subflock = int(scene.output.min_subflock);
  mp.close_distance = scene.output.close_distance;
  mp.search_radius = scene.radius;
  FlockMeter meter(mp, scene.periodicBox());
  std::vector<std::string> series_columns = seriesColumns();
  const std::vector<std::string> world_columns = worldSeriesColumns(scene);
  series_columns.insert(series_columns.end(), world_columns.begin(), world_columns.end());
  CsvWriter series(options.out_dir / "series.csv", series_columns);
  std::vector<double> row(series_columns.size());

  // Obstacles: contact events every step; predators: their tracks and catches.
  std::optional<ContactCounter> contacts;
  if (!scene.obstacles.empty()) contacts.emplace(flock, instance->obstacles());
  const Flock* predators = instance->predators();
  const Hunter* hunter = instance->hunter();
  std::optional<CsvWriter> predator_csv, catches_csv;
  FlockSnapshot predator_state;
  std::size_t catches_written = 0;
  if (predators) {
    predator_csv.emplace(
        options.out_dir / "predators.csv",
        std::vector<std::string>{"time_s", "predator", "x_m", "y_m", "z_m", "speed_mps", "state",
                                 "target", "nearest_bird_m"});
    catches_csv.emplace(options.out_dir / "catches.csv",
                        std::vector<std::string>{"time_s", "predator", "bird"});
  }
  std::optional<CsvWriter> trajectory;
  if (scene.output.trajectory_every > 0) {
    trajectory.emplace(options.out_dir / "trajectory.csv",
                       std::vector<std::string>{"step", "time_s", "bird", "x_m", "y_m", "z_m",
                                                "vx_mps", "vy_mps", "vz_mps", "qw", "qx", "qy",
                                                "qz", "wx_radps", "wy_radps", "wz_radps"});
  }

  // Several [[flock]] entries (the collision experiment): each bird's spawn group, each group's
  // mean velocity at the start, and the approach axis from group 0's centroid to group 1's.
  std::vector<int> group;
  for (std::size_t k = 0; k < scene.flocks.size(); ++k)
    group.insert(group.end(), std::size_t(scene.flocks[k].count), int(k));
  const std::size_t groups = scene.flocks.size();
  std::vector<Vec3> start_velocity(groups, Vec3::Zero()), group_velocity(groups);
  Vec3 axis_origin = Vec3::Zero(), approach_axis = Vec3::UnitZ();
  std::vector<double> along0, along1;
  assert(group.size() == flock.size());
  if (groups >= 2) {
    FlockSnapshot s0;
    flock.readState(s0);
    std::vector<Vec3> c0, c1;
    for (std::size_t i = 0; i < s0.size(); ++i) {
      start_velocity[std::size_t(group[i])] += s0.velocity[i];
      if (group[i] == 0) c0.push_back(s0.position[i]);
      if (group[i] == 1) c1.push_back(s0.position[i]);
    }
    axis_origin = flockCentroid(c0, scene.periodicBox());
    const Vec3 d =
        scene.periodicBox().displacement(axis_origin, flockCentroid(c1, scene.periodicBox()));
    if (d.norm() > 0) approach_axis = d.normalized();
  }

  const double dt = scene.simulation.dt;
  const long steps = options.spawn_only ? 0 : std::lround(scene.simulation.duration / dt);
  const long series_every = std::max(1L, std::lround(scene.output.series_interval / dt));
  FlockSnapshot state;
  RunResult result;
  auto record = [&](long step) {
    flock.readState(state);
    const bool perceived = step > 0;
    result.last = meter.measure(
        state, perceived ? instance->boundaryActive() : std::span<const std::uint8_t>{});
    const FlockMetrics& m = result.last;
    const double base[] = {
        step * dt,           m.mean_speed,        m.polarization,   m.largest_cluster_fraction,
        double(m.subflocks), m.mean_nn_distance,  m.close_fraction, m.isolated_fraction,
        m.extent[0],         m.extent[1],         m.extent[2],      m.ratio21(),
        m.ratio31(),         m.boundary_fraction, m.mean_height,    m.min_height,
        m.max_height};
    std::size_t c = std::copy(std::begin(base), std::end(base), row.begin()) - row.begin();
    const double n = double(std::max<std::size_t>(1, state.size()));
    if (groups >= 2) {
      // Mixing: the share of each bird's nearest visible neighbours from another group.
      const Neighbourhood& nb = flock.neighbourhood();
      double mixing = 0;
      long seen = 0;
      for (std::size_t i = 0; perceived && i < state.size() && nb.size(); ++i) {
        if (nb.count[i] == 0) continue;
        int other = 0;
        for (int m = 0; m < nb.count[i]; ++m)
          other += group[std::size_t(nb.nearest[i][m])] != group[i];
        mixing += double(other) / nb.count[i], ++seen;
      }
      // Overlap along the approach axis: group 0's 95th percentile past group 1's 5th [m].
      along0.clear(), along1.clear();
      std::fill(group_velocity.begin(), group_velocity.end(), Vec3::Zero());
      for (std::size_t i = 0; i < state.size(); ++i) {
        const double a =
            scene.periodicBox().displacement(axis_origin, state.position[i]).dot(approach_axis);
        if (group[i] == 0) along0.push_back(a);
        if (group[i] == 1) along1.push_back(a);
        group_velocity[std::size_t(group[i])] += state.velocity[i];
      }
      auto percentile = [](std::vector<double>& x, double f) {
        const auto k = x.begin() + std::ptrdiff_t(f * double(x.size() - 1));
        std::nth_element(x.begin(), k, x.end());
        return *k;
      };
      row[c++] = seen ? mixing / double(seen) : 0.0;
      row[c++] = std::max(0.0, percentile(along0, 0.95) - percentile(along1, 0.05));
      for (std::size_t k = 0; k < groups; ++k)
        row[c++] = angleDeg(start_velocity[k], group_velocity[k]);
    }
    if (contacts) {
      const double reach = scene.avoidance.look_ahead;
      double closest = reach;
      for (std::size_t i = 0; i < state.size(); ++i) {
        closest =
            std::min(closest, instance->obstacles().surfaceDistance(state.position[i], closest));
      }
      long seeing = 0;
      if (perceived) {
        for (double d : instance->avoidance()->sightDistance()) seeing += d < reach;
      }
      for (double v : {double(contacts->obstacleCollisions()), double(contacts->groundCollisions()),
                       double(contacts->touchingObstacles()), closest, double(seeing) / n}) {
        row[c++] = v;
      }
    }
    if (predators) {
      predators->readState(predator_state);
      double nearest = std::numeric_limits<double>::infinity();
      long chasing = 0;
      for (std::size_t k = 0; k < predator_state.size(); ++k) {
        double d = std::numeric_limits<double>::infinity();
        for (const Vec3& p : state.position) {
          d = std::min(d, scene.periodicBox().displacement(predator_state.position[k], p).norm());
        }
        nearest = std::min(nearest, d);
        const HuntState hs = hunter->state(k);
        chasing += hs == HuntState::kChase || hs == HuntState::kStrike;
        predator_csv->row({step * dt, double(k), predator_state.position[k].x(),
                           predator_state.position[k].y(), predator_state.position[k].z(),
                           predator_state.velocity[k].norm(), double(hs), double(hunter->target(k)),
                           d});
      }
      long reacting = 0;
      if (perceived) {
        for (std::uint8_t r : instance->escape()->reacting()) reacting += r;
      }
      // Turning by distance from the nearest predator: within D, D-2D, beyond 2D. A wave that
      // spreads shows as turning that rises in the outer bands after it rises near a strike.
      const double D = scene.escape.detection_radius;
      double alpha[3] = {0, 0, 0};
      long count[3] = {0, 0, 0};
      for (std::size_t i = 0; perceived && i < state.size(); ++i) {
        double d = std::numeric_limits<double>::infinity();
        for (const Vec3& p : predator_state.position) {
          d = std::min(d, scene.periodicBox().displacement(state.position[i], p).norm());
        }
        const int band = d < D ? 0 : d < 2 * D ? 1 : 2;
        alpha[band] += flock.telemetry(i).angular_acceleration.norm();
        ++count[band];
      }
      for (double v :
           {nearest, double(hunter->catches().size()), double(hunter->strikes()), double(chasing),
            double(reacting) / n, count[0] ? alpha[0] / double(count[0]) : 0.0,
            count[1] ? alpha[1] / double(count[1]) : 0.0,
            count[2] ? alpha[2] / double(count[2]) : 0.0}) {
        row[c++] = v;
      }
      const auto caught = hunter->catches();
      for (; catches_written < caught.size(); ++catches_written) {
        const Catch& k = caught[catches_written];
        catches_csv->row({k.time, double(k.predator), double(k.bird)});
      }
      predator_csv->flush();
      catches_csv->flush();
    }
    series.row(row);
    series.flush();
  };
  auto recordTrajectory = [&](long step) {
    flock.readState(state);
    for (std::size_t i = 0; i < state.size(); ++i) {
      const Vec3& p = state.position[i];
      const Vec3& v = state.velocity[i];
      const Quat& q = state.orientation[i];
      const Vec3& w = state.angular_velocity[i];
      trajectory->row({double(step), step * dt, double(i), p.x(), p.y(), p.z(), v.x(), v.y(), v.z(),
                       q.w(), q.x(), q.y(), q.z(), w.x(), w.y(), w.z()});
    }
  };

  // Field observables of the flock every observables_interval from the settle time on.
  std::optional<CsvWriter> observables;
  FieldParams field;
  field.link_distance = scene.output.cluster_distance;
  field.min_subflock = int(scene.output.min_subflock);
  field.gravity = Vec3(0, -scene.world.gravity, 0);
  const long observables_every = std::max(1L, std::lround(scene.output.observables_interval / dt));
  if (scene.output.observables) {
    observables.emplace(options.out_dir / "observables.csv", observableColumns());
  }
  auto recordObservables = [&](long step) {
    flock.readState(state);
    observables->row(observableValues(
        step * dt, measureField(state.position, state.velocity, scene.periodicBox(), field)));
    observables->flush();
  };

  // Energy over the measurement window [settle_time, duration].
  std::optional<EnergyMeter> energy;
  if (scene.output.energy) energy.emplace(flock.size());
  const long settle_steps = std::lround(scene.simulation.settle_time / dt);

  // Frequency analysis: |alpha_i| from each body every step (sample rate 1/dt).
  std::optional<FlockSpectrum> spectrum;
  std::optional<CsvWriter> spectrum_csv, spectrogram_csv;
  std::vector<double> samples(flock.size());
  if (scene.output.spectrum) {
    SpectrumParams sp;
    sp.window = int(scene.output.spectrum_window);
    sp.hop = int(scene.output.spectrum_hop);
    spectrum.emplace(flock.size(), 1.0 / dt, sp, options.threads);
    spectrum_csv.emplace(
        options.out_dir / "spectrum.csv",
        std::vector<std::string>{"time_s", "se_rad2ps4", "low_band_rad2ps4", "high_band_rad2ps4"});
    spectrogram_csv.emplace(options.out_dir / "spectrogram.csv",
                            std::vector<std::string>{"time_s", "frequency_hz", "power_rad2ps4"});
  }

  // Frames: an off-screen GL context and the scene renderer, only when asked for.
  std::unique_ptr<OffscreenContext> gl;
  std::unique_ptr<SceneRenderer> painter;
  if (scene.output.render || options.still) {
    gl = std::make_unique<OffscreenContext>(int(scene.render.width), int(scene.render.height));
    painter = std::make_unique<SceneRenderer>(world, *instance, scene.render);
  }
  const long frame_every = std::max(1L, std::lround(1.0 / (scene.render.fps * dt)));
  if (scene.output.render) std::filesystem::create_directories(options.out_dir / "frames");
  auto renderFrame = [&](long step) {
    const auto r0 = Clock::now();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05ld.png", result.frames);
    writePng(options.out_dir / "frames" / name, painter->render(step * dt));
    ++result.frames;
    result.render_seconds += seconds(r0);
  };
  record(0);
  if (trajectory) recordTrajectory(0);
  if (scene.output.render) renderFrame(0);
  auto last_progress = Clock::now();
  long flown = 0;
  for (long step = 1; step <= steps; ++step) {
    if (options.stop && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    flown = step;
    const auto t0 = Clock::now();
    world.stepSimulation(btScalar(dt), 1, btScalar(dt));
    result.step_seconds += seconds(t0);
    if (contacts) contacts->update(dispatcher);
    if (predators && predators->fault().set) {
      series.flush();
      if (trajectory) trajectory->flush();
      if (observables) observables->flush();
      throw NonFiniteError("predator: " + predators->fault().message() +
                           "; outputs up to there are in " + options.out_dir.string());
    }
    if (flock.fault().set) {
      series.flush();
      if (trajectory) trajectory->flush();
      if (observables) observables->flush();
      throw NonFiniteError(flock.fault().message() + "; outputs up to there are in " +
                           options.out_dir.string());
    }
    if (energy && step > settle_steps) energy->add(flock, dt);
    if (spectrum) {
      const auto a0 = Clock::now();
      for (std::size_t i = 0; i < samples.size(); ++i) {
        samples[i] = flock.telemetry(i).angular_acceleration.norm();
      }
      if (spectrum->add(samples, step * dt, options.threads)) {
        const SpectrumFrame& f = spectrum->frames().back();
        spectrum_csv->row({f.time, f.se, f.low, f.high});
        const auto power = spectrum->lastPower();
        for (std::size_t k = 0; k < power.size(); ++k) {
          spectrogram_csv->row({f.time, k * spectrum->binHz(), power[k]});
        }
      }
      result.analysis_seconds += seconds(a0);
    }
    if (step % series_every == 0) record(step);
    if (scene.output.render && step % frame_every == 0) renderFrame(step);
    if (trajectory && step % scene.output.trajectory_every == 0) recordTrajectory(step);
    if (observables && step >= settle_steps && step % observables_every == 0) {
      recordObservables(step);
    }
    if (options.progress && seconds(last_progress) >= 1.0) {
      options.progress({step * dt, steps * dt, seconds(start)});
      last_progress = Clock::now();
    }
  }
  if (trajectory) trajectory->flush();
  if (observables) observables->close();
  if (options.still) {
    const auto r0 = Clock::now();
    writePng(options.out_dir / "still.png", painter->render(flown * dt));
    result.render_seconds += seconds(r0);
  }
  if (scene.output.final_state) {
    flock.readState(state);
    CsvWriter out(options.out_dir / "final_state.csv",
                  {"bird", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "qw", "qx", "qy",
                   "qz", "wx_radps", "wy_radps", "wz_radps", "visible_birds", "boundary_active"});
    const auto boundary = instance->boundaryActive();
    const Neighbourhood& nb = flock.neighbourhood();
    for (std::size_t i = 0; i < state.size(); ++i) {
      const Vec3& p = state.position[i];
      const Vec3& v = state.velocity[i];
      const Quat& q = state.orientation[i];
      const Vec3& w = state.angular_velocity[i];
      out.row({double(i), p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), q.w(), q.x(), q.y(), q.z(),
               w.x(), w.y(), w.z(), nb.size() ? double(nb.visible[i]) : 0.0,
               boundary.empty() ? 0.0 : double(boundary[i])});
    }
  }
  if (energy) {
    std::vector<std::string> columns = {"bird"};
    for (const std::string& c : powerColumnNames()) columns.push_back(c);
    CsvWriter birds(options.out_dir / "energy_birds.csv", columns);
    for (std::size_t i = 0; i < energy->birds(); ++i) {
      std::vector<double> row = {double(i)};
      const std::vector<double> v = powerValues(energy->birdMean(i));
      row.insert(row.end(), v.begin(), v.end());
      birds.row(row);
    }
    CsvWriter mean(options.out_dir / "energy.csv", powerColumnNames());
    mean.row(powerValues(energy->flockMean()));
    result.energy = energy->flockMean();
    result.energy_samples = energy->samples();
  }
  if (spectrum) {
    spectrum_csv->flush();
    spectrogram_csv->flush();
    const SpectralEvents found = findSpectralEvents(
        spectrum->frames(), scene.simulation.settle_time, scene.output.event_threshold);
    const auto& events = found.events;
    result.trend_slope = found.slope;
    result.trend_intercept = found.intercept;
    CsvWriter out(options.out_dir / "events.csv", {"time_s", "se_rad2ps4", "deviation_percent"});
    for (const SpectralEvent& e : events) {
      out.row({e.time, e.se, 100 * e.deviation});
      result.event_energy += e.se / double(events.size());
    }
    result.spectral_events = int(events.size());
    long frames = 0;
    for (const SpectrumFrame& f : spectrum->frames()) {
      if (f.time < scene.simulation.settle_time) continue;
      result.low_band_energy += f.low, result.high_band_energy += f.high, ++frames;
    }
    if (frames) result.low_band_energy /= double(frames), result.high_band_energy /= double(frames);
  }
  result.steps = result.interrupted ? flown : steps;
  if (contacts) {
    result.obstacle_collisions = contacts->obstacleCollisions();
    result.ground_collisions = contacts->groundCollisions();
  }
  if (hunter) {
    result.catches = long(hunter->catches().size());
    result.strikes = hunter->strikes();
  }
  if (!result.interrupted) {  // a finished run only
    const FlockMetrics& m = result.last;
    // An analysis the scene did not ask for is not a measured zero: NaN, written "NA".
    constexpr double kNotRun = std::numeric_limits<double>::quiet_NaN();
    const bool spectral = scene.output.spectrum, powers = scene.output.energy;
    CsvWriter summary(options.out_dir / "summary.csv", summaryColumns());
    summary.row({double(scene.simulation.seed),
                 double(scene.birdCount()),
                 double(result.steps),
                 spectral ? double(result.spectral_events) : kNotRun,
                 spectral ? result.event_energy : kNotRun,
                 spectral ? result.low_band_energy : kNotRun,
                 spectral ? result.high_band_energy : kNotRun,
                 m.mean_speed,
                 m.polarization,
                 m.largest_cluster_fraction,
                 double(m.subflocks),
                 m.mean_nn_distance,
                 m.ratio21(),
                 m.ratio31(),
                 m.boundary_fraction,
                 powers ? result.energy.mech : kNotRun,
                 powers ? result.energy.turn : kNotRun,
                 powers ? result.energy.induced_turn : kNotRun,
                 contacts ? double(result.obstacle_collisions) : kNotRun,
                 hunter ? double(result.catches) : kNotRun,
                 seconds(start)});
  }
  result.stages = flock.stageTimes();
  result.wall_seconds = seconds(start);
  if (options.progress && !result.interrupted) {
    options.progress({steps * dt, steps * dt, result.wall_seconds});
  }
  return result;
}

}  // namespace flock2
