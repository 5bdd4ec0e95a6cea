#pragma once
// Frames of a scene running in a world: birds, predators, obstacles and any other bodies.

#include <memory>
#include <vector>

#include "flock2/bullet/flock_snapshot.hpp"
#include "flock2/render/body_meshes.hpp"
#include "flock2/render/renderer.hpp"
#include "flock2/scene/scene.hpp"

class btCollisionWorld;

namespace flock2 {

class SceneInstance;

/// Renders a SceneInstance and everything else in its world as [render] describes: birds as
/// instanced starling meshes or darts coloured by the chosen mode, predators as falcons, every
/// other collision object of the world (obstacles, the caller's own bodies) from its shape, and
/// the ground as a plane. Birds are drawn at their periodic image nearest the flock centroid.
/// Needs a current OpenGL 3.3 core context for its whole life (OffscreenContext).
class SceneRenderer {
 public:
  /// Throws RenderError (bad size, no GL 3.3) or MeshError (a bird or predator mesh file).
  SceneRenderer(const btCollisionWorld& world, const SceneInstance& scene,
                const RenderSettings& settings);
  ~SceneRenderer();

  /// Renders the current state at simulated time `time` [s] (it moves orbit cameras), with the
  /// time and colour mode written in the corner and the ramp legend in "acceleration" and
  /// "bank" modes.
  Image render(double time);
  /// The camera of the last render().
  const Camera& camera() const { return camera_; }

 private:
  Camera cameraAt(double time) const;

  const btCollisionWorld& world_;
  const SceneInstance& scene_;
  RenderSettings settings_;
  Renderer renderer_;
  int bird_mesh_ = -1, predator_mesh_ = -1;
  std::vector<MeshPlacement> statics_;
  FlockSnapshot birds_, predators_;
  std::vector<Vec3> bird_positions_, predator_positions_;
  std::vector<Colour> bird_colours_;
  Vec3 centroid_ = Vec3::Zero(), heading_ = Vec3::UnitX();
  Camera camera_;
};

}  // namespace flock2
