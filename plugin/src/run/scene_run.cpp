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

#include "flock2/analysis/field_observables.hpp"
#include "flock2/bullet/parallel_world.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/world/contact_counter.hpp"
#include "outputs/run_outputs.hpp"
#include "outputs/series_row.hpp"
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

// Creates the output folder and writes the resolved scene into it (before anything is built, as
// a run always has); nothing when the run records nothing.
Clock::time_point prepareFolder(const Scene& scene, const RunOptions& options) {
  const auto start = Clock::now();
  if (options.out_dir.empty()) return start;
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) {
    throw std::runtime_error(options.out_dir.string() + ": cannot create the output folder (" +
                             ec.message() + ")");
  }
  writeText(options.out_dir / "scene.toml", resolvedSceneToml(scene));
  return start;
}

// Sets gDbvtMargin for the life of a run and restores it afterwards.
struct MarginScope {
  btScalar saved = gDbvtMargin;
  explicit MarginScope(double m) { gDbvtMargin = btScalar(m); }
  ~MarginScope() { gDbvtMargin = saved; }
};

}  // namespace

// The world and everything in it, in construction order (destroyed in reverse: outputs first,
// then the scene, then the world).
struct SceneRun::Impl {
  Impl(const Scene& s, const RunOptions& o)
      : scene(s),
        options(o),
        start(prepareFolder(scene, options)),
        margin(options.dbvt_margin),
        dispatcher(&config),
        world(&dispatcher, &broadphase, &solver, &config, std::max(1, options.threads)) {
    world.setGravity(btVector3(0, btScalar(-scene.world.gravity), 0));  // birds apply their own
    instance = addSceneToWorld(world, scene, options.threads);
    if (!scene.obstacles.empty()) contacts.emplace(instance->flock(), instance->obstacles());
    run.emplace(scene, options, world, *instance, contacts ? &*contacts : nullptr, result, start);
    metrics = std::make_unique<SeriesRow>(*run);
    if (!options.out_dir.empty()) outputs = makeRunOutputs(*run);
    planned = options.spawn_only ? 0 : std::lround(scene.simulation.duration / run->dt);
    for (const auto& o : outputs) o->afterStep(*run, 0);
  }

  void flushAll() {
    for (const auto& o : outputs) o->flush();
  }

  // One world step, its checks and its records.
  void stepOnce() {
    const auto t0 = Clock::now();
    world.stepSimulation(btScalar(run->dt), 1, btScalar(run->dt));
    result.step_seconds += seconds(t0);
    ++flown;
    if (contacts) contacts->update(dispatcher);
    // A non-finite state stops the run; every output is flushed to its last whole row first.
    const Flock* predators = instance->predators();
    const Flock& flock = instance->flock();
    if ((predators && predators->fault().set) || flock.fault().set) {
      failed = true;
      flushAll();
      const std::string where = options.out_dir.empty()
                                    ? std::string()
                                    : "; outputs up to there are in " + options.out_dir.string();
      if (predators && predators->fault().set)
        throw NonFiniteError("predator: " + predators->fault().message() + where);
      throw NonFiniteError(flock.fault().message() + where);
    }
    for (const auto& o : outputs) o->afterStep(*run, flown);
  }

  const Scene scene;
  const RunOptions options;
  const Clock::time_point start;
  MarginScope margin;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  ParallelDynamicsWorld world;
  std::unique_ptr<SceneInstance> instance;
  std::optional<ContactCounter> contacts;  // obstacles: contact events every step
  RunResult result;
  std::optional<RunContext> run;
  std::unique_ptr<SeriesRow> metrics;  // seriesRow() on demand, apart from series.csv's
  std::vector<std::unique_ptr<RunOutput>> outputs;
  long planned = 0;
  long flown = 0;
  bool failed = false;
  bool finished = false;
};

SceneRun::SceneRun(const Scene& scene, const RunOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}

SceneRun::~SceneRun() {
  try {
    finish();
  } catch (...) {  // a destructor does not throw; the files are closed either way
  }
}

void SceneRun::checkStep(long steps) const {
  const Impl& m = *impl_;
  if (m.finished) throw std::logic_error("SceneRun::step: the run has finished");
  if (m.failed) {
    throw std::logic_error("SceneRun::step: the run stopped on a non-finite value");
  }
  if (steps < 0) throw std::invalid_argument("SceneRun::step: a negative number of steps");
  if (recording() && steps > m.planned - m.flown) {
    throw std::out_of_range(
        "the scene's simulation.duration is " + std::to_string(m.planned) + " steps and " +
        std::to_string(m.flown) + " are flown, so " + std::to_string(steps) +
        " more would run past the end of the recorded run; raise simulation.duration (or "
        "record nothing) to fly longer");
  }
}

long SceneRun::step(long steps) {
  checkStep(steps);
  Impl& m = *impl_;
  long done = 0;
  for (; done < steps; ++done) {
    if (m.options.stop && m.options.stop->load()) break;
    m.stepOnce();
  }
  return done;
}

long SceneRun::stepsFlown() const {
  return impl_->flown;
}
long SceneRun::plannedSteps() const {
  return impl_->planned;
}
double SceneRun::time() const {
  return double(impl_->flown) * impl_->run->dt;
}
bool SceneRun::recording() const {
  return !impl_->options.out_dir.empty();
}
bool SceneRun::finished() const {
  return impl_->finished;
}

const RunResult& SceneRun::finish() {
  Impl& m = *impl_;
  if (m.finished) return m.result;
  m.finished = true;
  m.result.interrupted = m.flown < m.planned;
  m.result.steps = m.flown;
  if (m.contacts) {
    m.result.obstacle_collisions = m.contacts->obstacleCollisions();
    m.result.ground_collisions = m.contacts->groundCollisions();
  }
  // After a non-finite stop the streamed files end at their last whole row and nothing else is
  // written (closing them renames them into place).
  if (!m.failed) {
    for (const auto& o : m.outputs) o->finish(*m.run);
  }
  m.outputs.clear();
  m.result.stages = m.instance->flock().stageTimes();
  m.result.wall_seconds = seconds(m.start);
  return m.result;
}

const Scene& SceneRun::scene() const {
  return impl_->scene;
}
const SceneInstance& SceneRun::instance() const {
  return *impl_->instance;
}
const Flock& SceneRun::flock() const {
  return impl_->instance->flock();
}
const FlockSnapshot& SceneRun::state() const {
  return impl_->run->state(impl_->flown);
}
const std::vector<std::string>& SceneRun::seriesColumnNames() const {
  return impl_->metrics->columns();
}
std::vector<double> SceneRun::seriesRow() const {
  impl_->metrics->measure(*impl_->run, impl_->flown);
  return impl_->metrics->row();
}
std::vector<double> SceneRun::observablesRow() const {
  const FlockSnapshot& s = state();
  return observableValues(time(), measureField(s.position, s.velocity, impl_->scene.periodicBox(),
                                               observablesParams(impl_->scene)));
}
const RunResult& SceneRun::result() const {
  return impl_->result;
}

RunResult runScene(const Scene& scene, const RunOptions& options) {
  SceneRun run(scene, options);
  const long steps = run.plannedSteps();
  const double dt = scene.simulation.dt;
  const auto start = Clock::now();
  auto last_progress = start;
  while (run.stepsFlown() < steps) {
    if (run.step(1) == 0) break;  // RunOptions::stop
    if (options.progress && seconds(last_progress) >= 1.0) {
      options.progress({run.time(), steps * dt, seconds(start)});
      last_progress = Clock::now();
    }
  }
  const RunResult result = run.finish();
  if (options.progress && !result.interrupted) {
    options.progress({steps * dt, steps * dt, result.wall_seconds});
  }
  return result;
}

}  // namespace flock2
