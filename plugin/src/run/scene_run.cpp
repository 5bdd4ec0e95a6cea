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

#include "flock2/bullet/parallel_world.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/world/contact_counter.hpp"
#include "outputs/run_outputs.hpp"
#include "run_output.hpp"

namespace flock2 {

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
  std::optional<ContactCounter> contacts;  // obstacles: contact events every step
  if (!scene.obstacles.empty()) contacts.emplace(flock, instance->obstacles());

  RunResult result;
  const RunContext run(scene, options, world, *instance, contacts ? &*contacts : nullptr, result,
                       start);
  const std::vector<std::unique_ptr<RunOutput>> outputs = makeRunOutputs(run);
  auto flushAll = [&] {
    for (const auto& o : outputs) o->flush();
  };

  const double dt = scene.simulation.dt;
  const long steps = options.spawn_only ? 0 : std::lround(scene.simulation.duration / dt);
  for (const auto& o : outputs) o->afterStep(run, 0);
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
    // A non-finite state stops the run; every output is flushed to its last whole row first.
    const Flock* predators = instance->predators();
    if (predators && predators->fault().set) {
      flushAll();
      throw NonFiniteError("predator: " + predators->fault().message() +
                           "; outputs up to there are in " + options.out_dir.string());
    }
    if (flock.fault().set) {
      flushAll();
      throw NonFiniteError(flock.fault().message() + "; outputs up to there are in " +
                           options.out_dir.string());
    }
    for (const auto& o : outputs) o->afterStep(run, step);
    if (options.progress && seconds(last_progress) >= 1.0) {
      options.progress({step * dt, steps * dt, seconds(start)});
      last_progress = Clock::now();
    }
  }
  result.steps = result.interrupted ? flown : steps;
  if (contacts) {
    result.obstacle_collisions = contacts->obstacleCollisions();
    result.ground_collisions = contacts->groundCollisions();
  }
  for (const auto& o : outputs) o->finish(run);
  result.stages = flock.stageTimes();
  result.wall_seconds = seconds(start);
  if (options.progress && !result.interrupted) {
    options.progress({steps * dt, steps * dt, result.wall_seconds});
  }
  return result;
}

}  // namespace flock2
