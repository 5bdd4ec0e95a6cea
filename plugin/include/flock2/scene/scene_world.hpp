#pragma once
// Putting a scene into a caller's Bullet world.

#include <filesystem>
#include <memory>

#include "flock2/bullet/flock.hpp"
#include "flock2/scene/scene.hpp"
#include "flock2/social/flock2_perception.hpp"
#include "flock2/social/reynolds_perception.hpp"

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
  const btRigidBody* ground() const { return ground_.get(); }
  const Scene& scene() const { return scene_; }

 private:
  friend std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld&, const Scene&,
                                                        int);
  SceneInstance(btDiscreteDynamicsWorld& world, const Scene& scene);

  btDiscreteDynamicsWorld& world_;
  Scene scene_;
  std::unique_ptr<btCollisionShape> ground_shape_;
  std::unique_ptr<btRigidBody> ground_;
  std::unique_ptr<Flock2Perception> perception_;  // declared before the flock that uses them
  std::unique_ptr<ReynoldsPerception> reynolds_;
  std::unique_ptr<Flock> flock_;
};

/// Adds the scene's ground (a finite static box under the bounds, never an infinite plane) and
/// its birds (spawned from the scene's seed) to `world`, wires the Flock2 perception, the
/// neighbour search and the wrap-around, and returns handles to what it added. Birds fly from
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
