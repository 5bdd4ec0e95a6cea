#pragma once
// Putting a scene into a caller's Bullet world.

#include <filesystem>
#include <memory>

#include "flock2/bullet/demand_chain.hpp"
#include "flock2/bullet/flock.hpp"
#include "flock2/scene/scene.hpp"
#include "flock2/social/flock2_perception.hpp"
#include "flock2/social/reynolds_perception.hpp"
#include "flock2/world/hunter.hpp"
#include "flock2/world/obstacle_avoidance.hpp"
#include "flock2/world/obstacle_field.hpp"
#include "flock2/world/predator_escape.hpp"

class btDiscreteDynamicsWorld;
class btRigidBody;
class btCollisionShape;

namespace flock2 {

/// What a scene added to a world. Destroying it removes all of it again (the world must
/// outlive it).
class SceneInstance {
 public:
  ~SceneInstance();
  SceneInstance(SceneInstance&&) = delete;

  /// The birds of every [[flock]] entry, in file order (one Flock, one species).
  Flock& flock() { return *flock_; }
  const Flock& flock() const { return *flock_; }
  /// The Flock2 perception (null for the Reynolds model).
  const Flock2Perception* perception() const { return perception_.get(); }
  /// Per-bird boundary-term flags of the last substep (empty for Reynolds or before a step).
  std::span<const std::uint8_t> boundaryActive() const {
    return perception_ ? perception_->boundaryActive() : std::span<const std::uint8_t>{};
  }
  /// The ground body, or null when the scene has none.
  const btCollisionObject* ground() const;
  /// The ground and the [[obstacle]] entries (ground first when present).
  const ObstacleField& obstacles() const { return *obstacles_; }
  /// The birds' obstacle avoidance (null without [[obstacle]] entries).
  const ObstacleAvoidance* avoidance() const { return avoidance_.get(); }
  /// The [[predator]] entries as one flock of their own (null without predators), their
  /// hunting behaviour and the prey's escape term.
  const Flock* predators() const { return predators_.get(); }
  Flock* predators() { return predators_.get(); }
  const Hunter* hunter() const { return hunter_.get(); }
  const PredatorEscape* escape() const { return escape_.get(); }
  const Scene& scene() const { return scene_; }

  /// Checkpoints: the state the scene's parts carry from one substep to the next, between
  /// substeps: the flock's and the predators' (Flock::saveState), the perception's, the
  /// obstacle and escape terms' and the hunter's. The bodies themselves are the world's
  /// (saveWorldState()).
  void saveState(StateWriter& out) const;
  /// Reads what saveState() wrote into an instance of the same scene put into a world built the
  /// same way; throws CheckpointError when it does not fit.
  void loadState(StateReader& in);

 private:
  // Calls visit(part) for each stateful part in the checkpoint's order (null where absent).
  template <class Self, class Visit>
  static void forEachPart(Self& self, Visit&& visit);
  friend std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld&, const Scene&,
                                                        int);
  explicit SceneInstance(const Scene& scene);

  Scene scene_;
  std::unique_ptr<ObstacleField> obstacles_;
  bool has_ground_ = false;
  // Demand sources and terms, declared before the flocks that use them.
  std::unique_ptr<Flock2Perception> perception_;
  std::unique_ptr<ReynoldsPerception> reynolds_;
  std::unique_ptr<ObstacleAvoidance> avoidance_, predator_avoidance_;
  std::unique_ptr<PredatorEscape> escape_;
  std::unique_ptr<Hunter> hunter_;
  std::unique_ptr<DemandChain> chain_, predator_chain_;
  std::unique_ptr<Flock> flock_;  // constructed first, so its hook runs first each substep
  std::unique_ptr<Flock> predators_;
};

/// Adds the scene's ground (a finite static box under the bounds, never an infinite plane), its
/// obstacles (meshes read with assimp), its birds (spawned from the scene's seed) and its
/// predators to `world`; wires the Flock2 perception with obstacle avoidance and predator
/// escape, the hunting behaviour, the neighbour search and the wrap-around; and returns handles
/// to what it added. Throws MeshError for a mesh file that cannot be read. Birds fly from
/// the next stepSimulation() on, one flock substep per Bullet substep; step the world at the
/// scene's dt. `threads` is the flock's thread count. Throws std::invalid_argument for a scene
/// that cannot be built (loadScene has already checked files it read).
std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld& world, const Scene& scene,
                                               int threads = 1);

/// Loads the scene file `path` (loadScene, which throws SceneError for a bad file) and adds it
/// to `world` as above.
std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld& world,
                                               const std::filesystem::path& path, int threads = 1);

}  // namespace flock2
