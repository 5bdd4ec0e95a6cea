#include "flock2/run/scene_run.hpp"

#include <btBulletDynamicsCommon.h>

#include <cassert>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "flock2/analysis/field_observables.hpp"
#include "flock2/bullet/parallel_world.hpp"
#include "flock2/bullet/world_state.hpp"
#include "flock2/run/checkpoint.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/version.hpp"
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
  if (options.out_dir.empty() || options.resume) return start;  // a resumed run keeps its own
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) {
    throw std::runtime_error(options.out_dir.string() + ": cannot create the output folder (" +
                             ec.message() + ")");
  }
  writeText(options.out_dir / "scene.toml", resolvedSceneToml(scene));
  return start;
}

// The checkpoint a resumed run continues from (none for a run from the start).
std::optional<LoadedCheckpoint> loadForResume(const Scene& scene, const RunOptions& options,
                                              std::uint64_t hash) {
  if (!options.resume) return std::nullopt;
  if (options.out_dir.empty()) {
    throw std::invalid_argument("RunOptions::resume needs the run's folder as out_dir");
  }
  LoadedCheckpoint c = readCheckpoint(options.out_dir, hash);
  const long planned = std::lround(scene.simulation.duration / scene.simulation.dt);
  if (c.header.step < 0 || c.header.step > planned) {
    throw CheckpointError(c.path.string() + ": corrupt checkpoint: step " +
                          std::to_string(c.header.step) + " of a " + std::to_string(planned) +
                          "-step run");
  }
  return c;
}

// The wall time the run had taken before its checkpoint [s], read ahead of the rest.
double wallBefore(const std::optional<LoadedCheckpoint>& c) {
  if (!c) return 0;
  StateReader in(c->payload.data(), c->payload.size(), c->path.string());
  in.section("RUNS");
  in.get<std::int64_t>();
  return in.get<double>();
}

// The streamed files of a recording run: every CSV open in the folder (`name.partial`), by
// name, with its length [bytes] (after the outputs were flushed).
std::map<std::string, std::uint64_t> streamedFiles(const std::filesystem::path& dir) {
  std::map<std::string, std::uint64_t> files;
  const std::string suffix = ".csv.partial";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= suffix.size() || !name.ends_with(suffix)) continue;
    files[name.substr(0, name.size() - std::string(".partial").size())] = entry.file_size();
  }
  return files;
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
        hash(sceneHash(scene)),
        checkpoint(loadForResume(scene, options, hash)),
        start(prepareFolder(scene, options) -
              std::chrono::duration_cast<Clock::duration>(
                  std::chrono::duration<double>(wallBefore(checkpoint)))),
        margin(options.dbvt_margin),
        dispatcher(&config),
        world(&dispatcher, &broadphase, &solver, &config, std::max(1, options.threads)) {
    world.setGravity(btVector3(0, btScalar(-scene.world.gravity), 0));  // birds apply their own
    // Results that do not depend on the broadphase's past, so a checkpoint can be resumed.
    makeWorldOrderIndependent(world);
    instance = addSceneToWorld(world, scene, options.threads);
    if (!scene.obstacles.empty()) contacts.emplace(instance->flock(), instance->obstacles());
    run.emplace(scene, options, world, *instance, contacts ? &*contacts : nullptr, result, start);
    planned = options.spawn_only ? 0 : std::lround(scene.simulation.duration / run->dt);
    checkpoint_every = std::lround(scene.output.checkpoint_every / run->dt);
    std::optional<StateReader> in;
    if (checkpoint) {
      in.emplace(checkpoint->payload.data(), checkpoint->payload.size(), checkpoint->path.string());
      readRunSection(*in);
    }
    // Made at the spawn, as in the run that wrote the checkpoint (the collision columns keep
    // the spawn's velocities); the checkpoint's state goes in after.
    metrics = std::make_unique<SeriesRow>(*run);
    if (!options.out_dir.empty()) outputs = makeRunOutputs(*run);
    if (!in) {
      for (const auto& o : outputs) o->afterStep(*run, 0);
      return;
    }
    restoreWorldState(world, *in);
    instance->loadState(*in);
    if (in->get<std::uint8_t>() != contacts.has_value()) {
      throw CheckpointError(in->what() +
                            ": the checkpoint's scene has no obstacles where this "
                            "one has, or the other way round: it belongs to another scene");
    }
    if (contacts) contacts->loadState(*in);
    if (in->get<std::uint64_t>() != outputs.size()) {
      throw CheckpointError(in->what() +
                            ": the checkpoint records other outputs than this "
                            "scene writes: it belongs to another scene");
    }
    for (const auto& o : outputs) o->loadState(*in);
    in->expectEnd();
    result.resumed_at = flown;
    checkpointed = flown;
    result.resume_note = checkpoint->note;
    checkpoint.reset();  // the payload is no longer needed
  }

  // The checkpoint's first sections: where the run stood and which files it streams.
  void readRunSection(StateReader& in) {
    in.section("RUNS");
    flown = long(in.get<std::int64_t>());
    if (flown != checkpoint->header.step) {
      throw CheckpointError(in.what() + ": corrupt checkpoint: its header says step " +
                            std::to_string(checkpoint->header.step) + ", its state step " +
                            std::to_string(flown));
    }
    in.get<double>();  // the wall time before, read ahead (wallBefore)
    in.get(result.step_seconds);
    result.resumed_step_seconds = result.step_seconds;
    in.get(result.analysis_seconds);
    in.get(result.render_seconds);
    result.frames = long(in.get<std::int64_t>());
    in.get(result.last);
    in.section("FILE");
    const auto files = in.get<std::uint64_t>();
    for (std::uint64_t f = 0; f < files; ++f) {
      const std::string name = in.getString();
      run->resume_files[name] = in.get<std::uint64_t>();
    }
    run->resuming = true;
  }

  void writeCheckpoint() {
    if (checkpointed == flown) return;  // this step's is written
    const auto t0 = Clock::now();
    flushAll();
    StateWriter out;
    out.section("RUNS");
    out.put(std::int64_t(flown));
    out.put(seconds(start));
    out.put(result.step_seconds);
    out.put(result.analysis_seconds);
    out.put(result.render_seconds);
    out.put(std::int64_t(result.frames));
    out.put(result.last);
    out.section("FILE");
    const auto files = streamedFiles(options.out_dir);
    out.put(std::uint64_t(files.size()));
    for (const auto& [name, size] : files) {
      out.putString(name);
      out.put(size);
    }
    saveWorldState(world, out);
    instance->saveState(out);
    out.put(std::uint8_t(contacts.has_value()));
    if (contacts) contacts->saveState(out);
    out.put(std::uint64_t(outputs.size()));
    for (const auto& o : outputs) o->saveState(out);
    result.checkpoint_bytes = flock2::writeCheckpoint(
        options.out_dir, {kCheckpointFormat, hash, flown, commitId()}, out.bytes());
    ++result.checkpoints;
    checkpointed = flown;
    result.checkpoint_seconds += seconds(t0);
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
    if (checkpoint_every > 0 && flown % checkpoint_every == 0 && flown < planned) writeCheckpoint();
  }

  const Scene scene;
  const RunOptions options;
  const std::uint64_t hash;                    // sceneHash(scene)
  std::optional<LoadedCheckpoint> checkpoint;  // resuming: what it continues, until it has
  const Clock::time_point start;               // shifted back by the wall time before a resume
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
  long checkpoint_every = 0;  // steps; 0 = only when asked
  long checkpointed = -1;     // the step of the last checkpoint written or resumed from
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

bool SceneRun::canCheckpoint() const {
  const Impl& m = *impl_;
  return recording() && !m.finished && !m.failed;
}

void SceneRun::writeCheckpoint() {
  Impl& m = *impl_;
  if (!recording()) throw std::logic_error("SceneRun::writeCheckpoint: the run records nothing");
  if (m.finished || m.failed) {
    throw std::logic_error("SceneRun::writeCheckpoint: the run has finished or failed");
  }
  m.writeCheckpoint();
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
    if (options.pause_after > 0 && run.stepsFlown() >= options.pause_after) break;
    if (run.step(1) == 0) break;  // RunOptions::stop
    if (options.progress && seconds(last_progress) >= 1.0) {
      options.progress({run.time(), steps * dt, seconds(start)});
      last_progress = Clock::now();
    }
  }
  // Stopped early (a signal, or pause_after): the state goes into a checkpoint first, so the
  // run can be resumed.
  if (run.stepsFlown() < steps && run.canCheckpoint()) run.writeCheckpoint();
  const RunResult result = run.finish();
  if (options.progress && !result.interrupted) {
    options.progress({steps * dt, steps * dt, result.wall_seconds});
  }
  return result;
}

}  // namespace flock2
