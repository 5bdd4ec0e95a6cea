#include "flock2/scene/scene_world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "../bullet/convert.hpp"
#include "flock2/scene/scene_loader.hpp"

namespace flock2 {
namespace {

// Uniform double in [0, 1) from 53 random bits: the same on every platform for one seed.
double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

// Ground slab thickness [m] and how far it reaches past the bounds [m] (ours).
constexpr double kGroundThickness = 2.0;
constexpr double kGroundOverhang = 20.0;

}  // namespace

SceneInstance::SceneInstance(btDiscreteDynamicsWorld& world, const Scene& scene)
    : world_(world), scene_(scene) {}

SceneInstance::~SceneInstance() {
  flock_.reset();
  if (ground_) world_.removeRigidBody(ground_.get());
}

std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld& world, const Scene& scene,
                                               int threads) {
  std::unique_ptr<SceneInstance> inst(new SceneInstance(world, scene));
  const WorldSettings& w = scene.world;
  if (w.ground) {
    const Vec3 half(0.5 * (w.max.x() - w.min.x()) + kGroundOverhang, 0.5 * kGroundThickness,
                    0.5 * (w.max.z() - w.min.z()) + kGroundOverhang);
    inst->ground_shape_ = std::make_unique<btBoxShape>(detail::toBullet(half));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, inst->ground_shape_.get());
    const Vec3 centre(0.5 * (w.min.x() + w.max.x()), w.ground_height - 0.5 * kGroundThickness,
                      0.5 * (w.min.z() + w.max.z()));
    info.m_startWorldTransform.setOrigin(detail::toBullet(centre));
    inst->ground_ = std::make_unique<btRigidBody>(info);
    world.addRigidBody(inst->ground_.get(), btBroadphaseProxy::StaticFilter,
                       btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }

  const PeriodicBox box = scene.periodicBox();
  inst->flock_ = std::make_unique<Flock>(world, scene.flightParams(), w.wind);
  Flock& flock = *inst->flock_;
  flock.setPeriodicBox(box);
  // n_i matters only up to B (the boundary weight is 0 from there on), and not at all for
  // Reynolds or without the boundary term: count up to what is used.
  NeighbourParams neighbours = scene.neighbourParams();
  const bool boundary_used = scene.simulation.model == "flock2" && scene.social.boundary > 0 &&
                             scene.social.boundary_size > 0;
  neighbours.count_cap =
      std::max({1, neighbours.neighbours,
                boundary_used ? int(std::ceil(scene.social.boundary_size)) : 0});
  flock.enableNeighbourSearch(neighbours);
  flock.setThreads(threads);
  if (scene.simulation.model == "reynolds") {
    inst->reynolds_ = std::make_unique<ReynoldsPerception>(
        scene.reynolds, scene.flight.mass, box, scene.altitudeLimits(), scene.social.ground_band,
        scene.social.ceiling_band);
    flock.setSteering(Steering::kForces);
    flock.setForceSource(inst->reynolds_.get());
    flock.setForceMinSpeed(scene.reynolds.min_speed);
  } else {
    inst->perception_ =
        std::make_unique<Flock2Perception>(scene.social, box, scene.altitudeLimits());
    flock.setDemandSource(inst->perception_.get());
    flock.setSteering(scene.simulation.steering == "kinematic" ? Steering::kKinematic
                                                               : Steering::kTorque);
  }

  // Spawns: per bird, position draws then one heading draw, flocks in file order.
  std::mt19937_64 rng(scene.simulation.seed);
  constexpr double kRad = std::numbers::pi / 180.0;
  for (const FlockSpawn& f : scene.flocks) {
    for (std::int64_t b = 0; b < f.count; ++b) {
      Vec3 offset;
      if (f.shape == "ball") {
        do {
          offset = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        } while (offset.squaredNorm() > 1.0);
        offset *= f.radius;
      } else {
        offset = Vec3(uniform(rng, -0.5, 0.5) * f.size.x(), uniform(rng, -0.5, 0.5) * f.size.y(),
                      uniform(rng, -0.5, 0.5) * f.size.z());
      }
      const double heading =
          (f.heading + uniform(rng, -0.5, 0.5) * f.heading_spread) * kRad;
      const Vec3 velocity = f.speed * Vec3(std::cos(heading), 0.0, std::sin(heading));
      flock.addBird({box.wrapped(f.center + offset), velocity});
    }
  }
  return inst;
}

std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld& world,
                                               const std::filesystem::path& path, int threads) {
  return addSceneToWorld(world, loadScene(path), threads);
}

}  // namespace flock2
