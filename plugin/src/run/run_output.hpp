#pragma once
// One output of a run (a CSV file, frames, a summary) and what it may see of the run. runScene
// builds the outputs a scene asks for, in a fixed order, and drives them:
//   afterStep(run, 0)        once, at the spawn (t = 0), before any step is flown (not when
//                            resuming: then loadState(in) instead, after construction);
//   afterStep(run, step)     after every world step, in step order;
//   flush()                  when the run stops on a non-finite value, before the error;
//   finish(run)              once at the end, also after an interrupt (run.result->interrupted);
//   flush(), saveState(out)  at each checkpoint, between steps.
// An output writes only its own files and its own fields of RunResult; it reads the world
// through RunContext and does not step, move or change anything in it.

#include <btBulletDynamicsCommon.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flock2/io/state_stream.hpp"
#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/world/contact_counter.hpp"

namespace flock2 {

/// What every output reads: the scene and options, the world and its flock, and the birds'
/// state read once per step on first use.
class RunContext {
 public:
  RunContext(const Scene& scene, const RunOptions& options, btDiscreteDynamicsWorld& world,
             SceneInstance& instance, const ContactCounter* contacts, RunResult& result,
             std::chrono::steady_clock::time_point start)
      : scene(scene),
        options(options),
        world(world),
        instance(instance),
        flock(instance.flock()),
        contacts(contacts),
        result(&result),
        start(start),
        dt(scene.simulation.dt),
        settle_steps(std::lround(scene.simulation.settle_time / dt)) {}

  /// Where a streamed output's file `name` (in out_dir) continues: nothing for a run from the
  /// start; when resuming, its length at the checkpoint (a CsvWriter appends from there).
  /// Throws CheckpointError when resuming and the checkpoint has no record of the file.
  std::optional<std::uint64_t> resumeAt(const std::string& name) const {
    if (!resuming) return std::nullopt;
    const auto found = resume_files.find(name);
    if (found == resume_files.end()) {
      throw CheckpointError("the checkpoint has no record of " + name +
                            ", which this run streams: it belongs to another scene");
    }
    return found->second;
  }

  /// Every bird's state after `step`, read from the flock the first time it is asked for.
  const FlockSnapshot& state(long step) const {
    if (state_step_ != step) flock.readState(state_), state_step_ = step;
    return state_;
  }

  const Scene& scene;
  const RunOptions& options;
  btDiscreteDynamicsWorld& world;
  SceneInstance& instance;
  const Flock& flock;
  const ContactCounter* contacts;  ///< with obstacles: contacts counted up to this step
  RunResult* result;               ///< outputs fill their own fields
  const std::chrono::steady_clock::time_point start;  ///< when the run began (wall clock)
  const double dt;                                    ///< [s]
  const long settle_steps;                            ///< measurements count after this many steps
  bool resuming = false;  ///< the outputs continue files of a checkpointed run (resumeAt())
  /// When resuming: each streamed file's length when the checkpoint was written [bytes].
  std::map<std::string, std::uint64_t> resume_files;

 private:
  mutable FlockSnapshot state_;
  mutable long state_step_ = -1;
};

/// One output of a run (see the header comment for when each call is made).
class RunOutput {
 public:
  virtual ~RunOutput() = default;
  /// After the spawn (step 0) and after every step.
  virtual void afterStep(const RunContext& run, long step) = 0;
  /// Writes everything buffered, so each file ends at its last whole row.
  virtual void flush() {}
  /// The end of the run: the files written once, streams closed.
  virtual void finish(const RunContext&) {}
  /// Checkpoints: what this output has accumulated that is not in its files (running sums, a
  /// count of rows written), after flush(). Its streamed files are recorded by the run.
  virtual void saveState(StateWriter& out) const { (void)out; }
  /// See saveState(): called once, when resuming, after construction (with
  /// RunContext::resuming set) and before the first step.
  virtual void loadState(StateReader& in) { (void)in; }
};

/// The outputs `scene` asks for, in the order runScene drives them (each in its own file under
/// src/run/outputs/).
std::vector<std::unique_ptr<RunOutput>> makeRunOutputs(const RunContext& run);

}  // namespace flock2
