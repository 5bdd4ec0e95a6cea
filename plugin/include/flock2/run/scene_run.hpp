#pragma once
// Running a scene headless from start to end, writing its outputs.

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "flock2/analysis/energy.hpp"
#include "flock2/analysis/flock_metrics.hpp"
#include "flock2/bullet/flock.hpp"
#include "flock2/scene/scene.hpp"

namespace flock2 {

/// How far a run has got (for progress lines).
struct RunProgress {
  double time = 0;          ///< simulated time reached [s]
  double duration = 0;      ///< simulated time of the whole run [s]
  double wall_seconds = 0;  ///< elapsed wall time [s]
};

/// Options of runScene() and SceneRun.
struct RunOptions {
  /// Created if missing; outputs are written into it. Empty: a SceneRun records nothing (no
  /// file is written; runScene() then only measures).
  std::filesystem::path out_dir;
  int threads = 1;  ///< flock threads; the outputs do not depend on it
  /// Called about once per wall second and at the end (may be empty).
  std::function<void(const RunProgress&)> progress;
  /// Bullet's gDbvtMargin for the run [m] (a process-wide Bullet global, restored afterwards).
  /// 0.5 instead of Bullet's 0.05 stops birds moving 5 cm a step from leaving their fattened
  /// broadphase leaves every other step (at 20,000 birds it cut updateAabbs from 14.1 to 3.6 ms;
  /// docs/design.md, "Measured facts about Bullet 3.24"); it changes no result, since neighbour
  /// tests are exact, and cuts Bullet's step by 40 % at 5,000 birds.
  double dbvt_margin = 0.5;
  /// Render one still of the end state as still.png ([render] settings), whatever
  /// output.render says.
  bool still = false;
  /// Fly no step: the outputs (and the still) show the spawn, t = 0 (flock2 render --frame 0).
  bool spawn_only = false;
  /// When set and true, the run stops after the current step, writes the final state and
  /// closes every file (e.g. from a SIGINT handler). RunResult::interrupted tells.
  const std::atomic<bool>* stop = nullptr;
  /// Continue the run recorded in out_dir from its latest checkpoint (checkpoint.bin) instead
  /// of starting it: `scene` must be the one in out_dir/scene.toml (the checkpoint's scene hash
  /// is checked), scene.toml is left as it is, the streamed outputs are cut back to where they
  /// stood at the checkpoint and appended to, and the run goes on from the checkpoint's step;
  /// its files come out byte for byte as those of the run flown without a break. Throws
  /// CheckpointError when there is no usable checkpoint (naming why).
  bool resume = false;
  /// runScene() only: stop after this many steps in all (fewer than the scene's), writing a
  /// checkpoint as an interrupt does, so the run can be continued in pieces (resume). 0: none.
  long pause_after = 0;
};

/// What a finished run measured.
struct RunResult {
  long steps = 0;            ///< steps flown (fewer than planned if interrupted)
  bool interrupted = false;  ///< stopped early by RunOptions::stop
  double wall_seconds = 0;
  double step_seconds = 0;  ///< wall time inside stepSimulation() [s], flock stages included
  StageTimes stages;        ///< the flock's share of step_seconds, by stage
  FlockMetrics last;        ///< the metrics of the last time-series row
  PowerTerms energy;        ///< flock means over [settle_time, duration] (output.energy)
  long energy_samples = 0;  ///< steps in the energy window
  // Frequency analysis (output.spectrum), over frames from settle_time on.
  int spectral_events = 0;                      ///< peaks of SE(t) above output.event_threshold
  double event_energy = 0;                      ///< mean SE at those peaks [(rad/s^2)^2]
  double low_band_energy = 0;                   ///< mean low-band power per frame
  double high_band_energy = 0;                  ///< mean high-band power per frame
  double analysis_seconds = 0;                  ///< wall time spent in the frequency analysis [s]
  double trend_slope = 0, trend_intercept = 0;  ///< the events' trend line of SE(t)
  long obstacle_collisions = 0;                 ///< new bird-obstacle contacts over the run
  long ground_collisions = 0;                   ///< new bird-ground contacts over the run
  long catches = 0;                             ///< predator catches over the run
  long strikes = 0;                             ///< predator strikes begun over the run
  long frames = 0;                              ///< PNG frames rendered (output.render)
  long resumed_at = 0;              ///< the step the run was resumed at (0: flown from the start)
  double resumed_step_seconds = 0;  ///< step_seconds of the pieces before a resume [s]
  std::string resume_note;          ///< why an older checkpoint was resumed from, when one was
  long checkpoints = 0;             ///< checkpoints written by this process
  double checkpoint_seconds = 0;    ///< wall time spent writing them [s]
  std::uint64_t checkpoint_bytes = 0;  ///< the size of the last one [bytes]
  double render_seconds = 0;           ///< wall time spent rendering and writing frames [s]
};

/// A run stopped by a non-finite value; the outputs written up to that step are complete CSV.
class NonFiniteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SceneInstance;

/// A run of a scene that its caller steps: the world, the scene in it and, when
/// RunOptions::out_dir is set, the outputs runScene() writes, recorded as the steps are flown.
/// runScene() is a SceneRun flown to the end; flown in pieces (step(n) any number of times) it
/// writes the same files, byte for byte. Not copyable; one thread at a time.
class SceneRun {
 public:
  /// Builds the world and puts the scene into it; when recording, writes scene.toml, opens the
  /// outputs and records the spawn (t = 0). Throws what addSceneToWorld() throws, and
  /// std::runtime_error if the output folder cannot be written.
  SceneRun(const Scene& scene, const RunOptions& options);
  /// Closes the outputs as finish() would if it has not been called.
  ~SceneRun();
  SceneRun(const SceneRun&) = delete;
  SceneRun& operator=(const SceneRun&) = delete;

  /// Flies `steps` steps of dt (one substep each) and records them. Stops early, before a step,
  /// when RunOptions::stop is set. While recording, a run flies at most plannedSteps() in all:
  /// more throws std::out_of_range naming simulation.duration (nothing is flown); without
  /// recording it flies as long as it is stepped. Throws NonFiniteError (after flushing every
  /// output to its last whole row) when a bird's state, force or torque turns non-finite; the
  /// run cannot be stepped after that, and finish() only closes the files. Throws
  /// std::logic_error after finish(). Returns the steps flown by this call.
  long step(long steps = 1);
  /// Throws what step(steps) would throw before flying anything (finished, stopped on a
  /// non-finite value, negative, past the recorded end); returns quietly otherwise.
  void checkStep(long steps) const;
  /// Writes the run's whole state to out_dir/checkpoint.bin (kept atomically, the one before as
  /// checkpoint-previous.bin; run/checkpoint.hpp): the world's bodies and contact points, the
  /// flock's, perception's, hunter's and contact counter's state, what every output has
  /// accumulated, and each streamed file's length after flushing it. Done by step() every
  /// output.checkpoint_every and by runScene() when stopped. Changes nothing the run computes.
  /// Nothing when this step's checkpoint is written already (or was resumed from).
  /// Throws std::logic_error when not recording, after finish() or a non-finite stop.
  void writeCheckpoint();
  /// Whether writeCheckpoint() can be called now.
  bool canCheckpoint() const;
  /// Steps flown so far.
  long stepsFlown() const;
  /// The scene's duration in steps, round(duration / dt); 0 with RunOptions::spawn_only.
  long plannedSteps() const;
  /// Simulated time flown [s]: stepsFlown() * dt.
  double time() const;
  /// Whether outputs are written (RunOptions::out_dir is set).
  bool recording() const;
  /// Ends the run: the outputs written once (final state, summary when all plannedSteps() were
  /// flown, still), every file closed. RunResult::interrupted is true when fewer steps than
  /// planned were flown (then summary.csv is not written, as for an interrupted CLI run).
  /// Idempotent: later calls return the same result.
  const RunResult& finish();
  bool finished() const;

  const Scene& scene() const;
  /// What the scene put into the world: the flock, its perception, obstacles, predators.
  const SceneInstance& instance() const;
  const Flock& flock() const;
  /// Every bird's state now (after the last step flown), read from the bodies once per step.
  /// The arrays keep their addresses for the life of the run; their values change with the
  /// next step.
  const FlockSnapshot& state() const;
  /// The columns of series.csv for this scene: seriesColumns() then worldSeriesColumns().
  const std::vector<std::string>& seriesColumnNames() const;
  /// The series.csv row of the state now (the values a row written now would hold), measured
  /// on demand; it changes nothing the run records.
  std::vector<double> seriesRow() const;
  /// The observables.csv row (observableColumns()) of the flock now, measured on demand with
  /// the scene's output.cluster_distance and output.min_subflock.
  std::vector<double> observablesRow() const;
  /// What the run has measured so far (complete after finish()).
  const RunResult& result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The columns of summary.csv (one row per run, written last), in order.
const std::vector<std::string>& summaryColumns();

/// The columns of series.csv for any scene, in order.
const std::vector<std::string>& seriesColumns();

/// The columns series.csv adds for a scene's flocks, obstacles and predators, in order:
/// with two or more [[flock]] entries (the collision experiment, paper section 3.4):
/// mixing_fraction (the mean share of a bird's nearest visible neighbours, up to [social]
/// neighbors, that belong to another entry), overlap_m (along the axis from entry 0's centroid
/// to entry 1's at the start: how far entry 0's 95th percentile has passed entry 1's 5th, 0 while
/// they are apart), heading_change_<k>_deg (the angle between entry k's mean velocity now and at
/// the start);
/// with [[obstacle]] entries: obstacle_collisions and ground_collisions (new bird contacts so
/// far, ContactCounter), touching_obstacles (birds in contact now), closest_obstacle_m (the
/// nearest bird's distance to an obstacle surface, up to [avoidance] look_ahead, which means
/// "none closer"), seeing_obstacle_fraction (birds whose rays hit an obstacle); with
/// [[predator]] entries: predator_distance_m (the nearest predator-to-bird distance), catches
/// and strikes (so far), predators_chasing (in chase or strike now), reacting_fraction (birds
/// reacting to a predator), and alpha_near/mid/far_radps2: the mean |angular acceleration| of
/// the birds within D, between D and 2 D, and beyond 2 D of the nearest predator (D = [escape]
/// detection_radius; 0 where a band is empty).
std::vector<std::string> worldSeriesColumns(const Scene& scene);

/// Runs `scene` in a world of its own (a SceneRun flown to its end) (dbvt broadphase, sequential
/// solver) at dt for its duration, one substep per step, writing into options.out_dir:
/// - scene.toml: the resolved scene (every default filled, seed, program version);
/// - series.csv: seriesColumns() and worldSeriesColumns() every output.series_interval, from t = 0;
/// - frames/frame_NNNNN.png (if output.render): [render] fps frames per simulated second from
///   t = 0; still.png (if RunOptions::still): the end state;
/// - predators.csv (with predators): each predator's position, speed and state at every series
///   row; catches.csv: one row per catch (time, predator, bird);
/// - final_state.csv: every bird at the end (if output.final_state);
/// - trajectory.csv (output.trajectory_format = "csv") or trajectory.h5 ("h5md", the H5MD
///   layout of io/h5md_writer.hpp): every bird's position, velocity, orientation quaternion and
///   angular velocity every output.trajectory_every steps (if > 0);
/// - observables.csv: the field observables of the flock (observableColumns()) every
///   output.observables_interval from settle_time on (if output.observables);
/// - energy.csv, energy_birds.csv: the flock means and each bird's means of the power terms
///   over (settle_time, duration] (if output.energy);
/// - spectrum.csv (time, SE, low and high band per frame), spectrogram.csv (time, frequency,
///   power) and events.csv (spectral events from settle_time on) (if output.spectrum);
/// - summary.csv: one row of summaryColumns(), written last and only by a run that finished, so
///   its presence marks a finished run (flock2 sweep resumes on it).
/// Throws std::runtime_error if an output cannot be written, and NonFiniteError (after flushing
/// the streamed outputs, so they end at the last good row) when a bird's state, force or torque
/// turns non-finite.
RunResult runScene(const Scene& scene, const RunOptions& options);

}  // namespace flock2
