#pragma once
// The Bullet adapter: a flock of birds as rigid bodies in a caller's btDiscreteDynamicsWorld,
// flown every substep by forces and torques only.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flock2/bullet/broadphase_neighbours.hpp"
#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/flight/flight_model.hpp"
#include "flock2/flight/flight_step.hpp"
#include "flock2/social/perception_interfaces.hpp"

class btDiscreteDynamicsWorld;
class btRigidBody;
class btCollisionShape;

namespace flock2 {

/// Collision group of birds; stays clear of Bullet's built-in groups 1..32. Birds are added
/// with mask AllFilter & ~kBirdGroup: they collide with everything but other birds.
inline constexpr int kBirdGroup = 1 << 6;

/// Where and how fast a new bird starts. It starts wings level, nose along its velocity.
struct BirdSpawn {
  Vec3 position = Vec3::Zero();   ///< [m]
  Vec3 velocity{10.0, 0.0, 0.0};  ///< [m/s], must not be vertical or zero (v_init: Appendix A)
};

/// Accumulated wall time of each stage of the flock's substep since construction [s].
struct StageTimes {
  double wrap = 0;        ///< moving birds across wrapped faces
  double gather = 0;      ///< bodies -> snapshot
  double neighbours = 0;  ///< broadphase neighbour search
  double perceive = 0;    ///< the demand source
  double fly = 0;         ///< flight model and applying forces and torques
  double total() const { return wrap + gather + neighbours + perceive + fly; }
};

/// How a flock's birds are moved.
enum class Steering {
  /// Flock2 as this project models it (docs/design.md, "The torque-driven flight model"): lift,
  /// drag, thrust and gravity as forces and a torque toward the attitude that realises the turn
  /// demand. The default.
  kTorque,
  /// Comparison mode (docs/design.md, "Reading the paper's perception equations"): the author's
  /// program turns birds by rotating the velocity vector directly. Each substep the velocity is
  /// rotated by the demand (paper eqs. 17-19, the one velocity write of the project), then lift,
  /// drag, thrust and gravity act as forces and the torque holds the attitude that carries the
  /// weight along the new direction.
  kKinematic,
  /// Force-based models (docs/design.md, "The Reynolds baseline"): the SocialForceSource's force
  /// moves the bird, plus a force holding the speed inside [force_min_speed, max_speed]; no
  /// aerodynamics or gravity act; a torque keeps the body along the velocity, wings level.
  kForces,
};

/// The first non-finite value the flock met (never silent NaNs; docs/design.md, "Reliability").
struct FlockFault {
  bool set = false;
  std::size_t bird = 0;       ///< lowest bird index that went bad in that substep
  long substep = 0;           ///< substep number (0 = the first)
  double time = 0;            ///< simulated time at the start of that substep [s]
  const char* quantity = "";  ///< "position", "velocity", "orientation", "angular velocity",
                              ///< "force" or "torque": the first bad one, in that order
  /// "non-finite torque of bird 12 at step 345 (t = 1.725 s)".
  std::string message() const;
};

/// What the flock computed for one bird in the last substep.
struct BirdTelemetry {
  FlightOutput flight;                       ///< forces, torque, commanded attitude (kForces: only
                                             ///< force and torque are set)
  TurnDemand demand;                         ///< the turn demand it flew
  Vec3 angular_acceleration = Vec3::Zero();  ///< (omega - omega_prev) / dt from the body [rad/s^2]
  Vec3 velocity = Vec3::Zero();      ///< velocity the forces were computed for [m/s] (kinematic:
                                     ///< after the rotation)
  Vec3 social_force = Vec3::Zero();  ///< kForces: the model's social force [N]
  Vec3 speed_force = Vec3::Zero();   ///< kForces: the force that held the speed band [N]
};

/// A flock attached to a caller's world.
///
/// Contract with Bullet's substep (docs/design.md, "Bullet rules" and "Measured facts about
/// Bullet 3.24"):
/// - When: once per substep, in the world's internal *pre-tick* callback, i.e. at the start of
///   btDiscreteDynamicsWorld::internalSingleStepSimulation, before motion prediction, collision
///   detection and the constraint solver. Forces applied there act in the same substep.
/// - Order: wrap (if a periodic box is set), gather, neighbours (if enabled), perceive (the
///   demand or social-force source), fly and apply, then the non-finite check of every bird
///   (fault()): a bird with a non-finite state, force or torque gets no force or torque.
/// - Reads: each bird's centre-of-mass position, linear and angular velocity and orientation;
///   the broadphase (read-only aabbTest queries, see BroadphaseNeighbourSearch).
/// - Writes: each bird's accumulated force and torque (clearForces(), applyCentralForce(),
///   applyTorque()). It never sets an orientation, and a velocity only in the named comparison
///   mode Steering::kKinematic. The one position write is the periodic wrap: a bird outside a
///   wrapped face is moved by exactly one box length (velocity and orientation kept) and its
///   broadphase AABB updated (updateSingleAabb), before any query.
///   It never touches the caller's bodies or the world's gravity.
/// - Gravity: birds carry BT_DISABLE_WORLD_GRAVITY and zero body gravity; their weight m g is
///   applied by the controller each substep, so any world gravity the caller uses for their own
///   bodies is left alone. Forces applied to a bird from outside the flock are cleared.
/// - Coexistence: a pre-tick callback the caller installed before constructing the Flock is kept
///   and still runs, first, and the world user info pointer is left as the caller set it (so a
///   caller's post-tick callback still sees its own pointer). Several flocks may share a world.
///   Installing a new pre-tick callback *after* constructing a Flock replaces the flock's hook.
/// - Threads: the hook runs on the thread that calls stepSimulation(); the gather, neighbour,
///   fly and apply loops fan out over setThreads() OpenMP threads, each bird on one thread, so
///   results do not depend on the thread count. Do not add or remove birds, or destroy the
///   flock, while the world is stepping. The step allocates nothing.
class Flock {
 public:
  /// Attaches to `world` (which must outlive the flock) with one species' `params`. `wind` is
  /// the uniform air velocity [m/s]. Throws std::invalid_argument for impossible parameters.
  Flock(btDiscreteDynamicsWorld& world, const FlightParams& params,
        const Vec3& wind = Vec3::Zero());
  /// Removes the birds from the world and detaches the pre-tick hook.
  ~Flock();
  Flock(const Flock&) = delete;
  Flock& operator=(const Flock&) = delete;

  /// Creates a bird rigid body (DISABLE_DEACTIVATION, group kBirdGroup) and returns its index.
  /// Set-up only: allocates. Throws std::invalid_argument for a zero or vertical velocity.
  std::size_t addBird(const BirdSpawn& spawn);
  std::size_t size() const { return bodies_.size(); }

  /// The rigid body of bird `i` (for reading; its forces are the flock's).
  const btRigidBody& body(std::size_t i) const { return *bodies_[i]; }
  /// The bird states gathered at the start of the last substep.
  const FlockSnapshot& snapshot() const { return snapshot_; }
  /// Reads the birds' current states from their bodies into `out` (resized on first use), for
  /// measuring between steps. Not for use while the world steps.
  void readState(FlockSnapshot& out) const;
  /// What the flock applied to bird `i` in the last substep.
  const BirdTelemetry& telemetry(std::size_t i) const { return telemetry_[i]; }

  /// Sets where turn demands come from (not owned; must outlive its use). Null means no demand:
  /// every bird flies level and straight.
  void setDemandSource(TurnDemandSource* source) {
    source_ = source;
    if (source_) source_->resize(bodies_.size());
  }
  /// Chooses how birds are moved (set-up only). kForces needs a SocialForceSource.
  void setSteering(Steering steering) { steering_ = steering; }
  Steering steering() const { return steering_; }
  /// The social-force model for Steering::kForces (not owned).
  void setForceSource(SocialForceSource* source) {
    force_source_ = source;
    if (force_source_) force_source_->resize(bodies_.size());
  }
  /// Lowest speed of Steering::kForces [m/s] (the paper's Reynolds runs: 10 m/s, section 3.1).
  void setForceMinSpeed(double speed) { force_min_speed_ = speed; }
  /// Turns on the broadphase neighbour search of every substep (its results reach the demand
  /// source through SubstepView::neighbours). Throws std::invalid_argument for bad params.
  void enableNeighbourSearch(const NeighbourParams& params);
  /// Sets the horizontal wrap-around (also used by the neighbour search). Set-up only.
  void setPeriodicBox(const PeriodicBox& box);
  const PeriodicBox& periodicBox() const { return box_; }
  /// The neighbours found in the last substep (empty before the first, or without a search).
  const Neighbourhood& neighbourhood() const { return neighbourhood_; }
  /// Threads for the per-bird loops (>= 1).
  void setThreads(int threads) { threads_ = threads < 1 ? 1 : threads; }
  int threads() const { return threads_; }
  /// The first non-finite state, force or torque met, checked for every bird every substep. From
  /// then on the flock applies no force or torque to that bird; a caller should stop (runScene
  /// throws NonFiniteError).
  const FlockFault& fault() const { return fault_; }
  /// Wall time spent per stage so far.
  const StageTimes& stageTimes() const { return times_; }
  const FlightModel& model() const { return model_; }
  const Vec3& wind() const { return wind_; }

  /// Substeps flown since construction.
  long substeps() const { return substeps_; }
  /// Checkpoints: what the flock carries from one substep to the next besides its bodies (which
  /// saveWorldState() keeps): each bird's angular velocity of the last substep (for its angular
  /// acceleration), the snapshot of the last substep (which other flocks' terms read before
  /// this one gathers again), the substep count and time, and the neighbour search's per-bird
  /// first-pass radius. Call between substeps.
  void saveState(StateWriter& out) const;
  /// See saveState(); throws CheckpointError for another bird count.
  void loadState(StateReader& in);
  /// Simulated time flown since construction [s].
  double time() const { return time_; }

 private:
  static void onSubstep(void* self, float dt);
  /// One substep: the stages below in order (the contract above), each timed in StageTimes.
  void substep(double dt);
  void wrapIntoBox();
  void gather();
  void perceive(double dt);
  void flyAndApply(double dt);
  void recordFault();

  btDiscreteDynamicsWorld& world_;
  FlightModel model_;
  Vec3 wind_;
  std::unique_ptr<btCollisionShape> shape_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  FlockSnapshot snapshot_;
  std::vector<Vec3> previous_angular_velocity_;
  std::vector<TurnDemand> demands_;
  std::vector<BirdTelemetry> telemetry_;
  TurnDemandSource* source_ = nullptr;
  SocialForceSource* force_source_ = nullptr;
  Steering steering_ = Steering::kTorque;
  double force_min_speed_ = 10.0;
  std::vector<Vec3> social_forces_;
  PeriodicBox box_;
  std::unique_ptr<BroadphaseNeighbourSearch> search_;
  Neighbourhood neighbourhood_;
  int threads_ = 1;
  StageTimes times_;
  FlockFault fault_;
  std::vector<const btBroadphaseProxy*> proxies_;  // per bird: its body's broadphase proxy
  std::vector<std::uint8_t> bad_;  // per bird: index into the quantity names + 1, 0 = fine
  long substeps_ = 0;
  double time_ = 0.0;
};

}  // namespace flock2
