#include "flock2/scene/scene_world.hpp"
#include "flock2/bullet/demand_chain.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "../bullet/convert.hpp"
#include "flock2/scene/scene_loader.hpp"

namespace flock2 {
namespace {

// Uniform double in [0, 1) from 53 random bits: the same on every platform for one seed.
double uniform01(std::mt19937_64& rng) {
  return double(rng() >> 11) * 0x1.0p-53;
}
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

// Ground slab thickness [m] and how far it reaches past the bounds [m] (ours).
constexpr double kGroundThickness = 2.0;
constexpr double kGroundOverhang = 20.0;

}  // namespace

SceneInstance::SceneInstance(const Scene& scene) : scene_(scene) {}

SceneInstance::~SceneInstance() {
  predators_.reset();
  flock_.reset();
  obstacles_.reset();
}

const btCollisionObject* SceneInstance::ground() const {
  return has_ground_ ? &obstacles_->object(0) : nullptr;
}

namespace {

// Rotation of an [[obstacle]]: about x, then y, then z (world axes) [deg].
Quat obstacleRotation(const Vec3& degrees) {
  return Quat(Eigen::AngleAxisd(radians(degrees.z()), Vec3::UnitZ()) *
              Eigen::AngleAxisd(radians(degrees.y()), Vec3::UnitY()) *
              Eigen::AngleAxisd(radians(degrees.x()), Vec3::UnitX()));
}

// The scene's obstacles; mesh files read once per (file, scale).
void addObstacles(ObstacleField& field, const Scene& scene) {
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>>
      meshes;
  for (const ObstacleSpec& o : scene.obstacles) {
    ObstacleShape shape;
    if (o.shape == ObstacleKind::kBox) {
      shape.kind = ObstacleShape::Kind::kBox;
      shape.size = o.size;
    } else if (o.shape == ObstacleKind::kSphere) {
      shape.kind = ObstacleShape::Kind::kSphere;
      shape.radius = o.radius;
    } else if (o.shape == ObstacleKind::kCylinder || o.shape == ObstacleKind::kCapsule) {
      shape.kind = o.shape == ObstacleKind::kCylinder ? ObstacleShape::Kind::kCylinder
                                                      : ObstacleShape::Kind::kCapsule;
      shape.radius = o.radius;
      shape.height = o.height;
    } else {
      shape.kind = o.convex ? ObstacleShape::Kind::kConvexMesh : ObstacleShape::Kind::kMesh;
      auto& mesh = meshes[{o.mesh, {o.scale.x(), o.scale.y(), o.scale.z()}}];
      if (!mesh) {
        TriangleMesh m = loadTriangleMesh(o.mesh);
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
          for (int a = 0; a < 3; ++a)
            m.vertices[3 * v + a] = float(m.vertices[3 * v + a] * o.scale[a]);
        }
        m.min = m.min.cwiseProduct(o.scale), m.max = m.max.cwiseProduct(o.scale);
        mesh = std::make_shared<const TriangleMesh>(std::move(m));
      }
      shape.mesh = mesh;
    }
    field.add(shape, {o.position, obstacleRotation(o.rotation)});
  }
}

}  // namespace

std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld& world, const Scene& scene,
                                               int threads) {
  std::unique_ptr<SceneInstance> inst(new SceneInstance(scene));
  const WorldSettings& w = scene.world;
  inst->obstacles_ = std::make_unique<ObstacleField>(world);
  if (w.ground) {  // the altitude band keeps birds off it, so rays do not look for it
    ObstacleShape slab;
    slab.kind = ObstacleShape::Kind::kBox;
    slab.size = Vec3(w.max.x() - w.min.x() + 2 * kGroundOverhang, kGroundThickness,
                     w.max.z() - w.min.z() + 2 * kGroundOverhang);
    const Vec3 centre(0.5 * (w.min.x() + w.max.x()), w.ground_height - 0.5 * kGroundThickness,
                      0.5 * (w.min.z() + w.max.z()));
    inst->obstacles_->add(slab, {centre, Quat::Identity()}, false);
    inst->has_ground_ = true;
  }
  addObstacles(*inst->obstacles_, scene);

  const PeriodicBox box = scene.periodicBox();
  inst->flock_ = std::make_unique<Flock>(world, scene.flightParams(), w.wind);
  Flock& flock = *inst->flock_;
  flock.setPeriodicBox(box);
  // n_i matters only up to B (the boundary weight is 0 from there on), and not at all for
  // Reynolds or without the boundary term: count up to what is used.
  NeighbourParams neighbours = scene.neighbourParams();
  const bool boundary_used = scene.simulation.model == SceneModel::kFlock2 &&
                             scene.social.boundary > 0 && scene.social.boundary_size > 0;
  neighbours.count_cap = std::max(
      {1, neighbours.neighbours, boundary_used ? int(std::ceil(scene.social.boundary_size)) : 0});
  neighbours.visible_offset =
      boundary_used && scene.social.boundary_centroid == BoundaryCentroid::kVisible;
  flock.enableNeighbourSearch(neighbours);
  flock.setThreads(threads);
  if (scene.simulation.model == SceneModel::kReynolds) {
    inst->reynolds_ = std::make_unique<ReynoldsPerception>(
        scene.reynolds, scene.flight.mass, box, scene.altitudeLimits(), scene.social.ground_band,
        scene.social.ceiling_band);
    flock.setSteering(Steering::kForces);
    flock.setForceSource(inst->reynolds_.get());
    flock.setForceMinSpeed(scene.reynolds.min_speed);
  } else {
    inst->perception_ =
        std::make_unique<Flock2Perception>(scene.socialParams(), box, scene.altitudeLimits());
    inst->chain_ = std::make_unique<DemandChain>(inst->perception_.get());
    if (!scene.obstacles.empty()) {
      inst->avoidance_ =
          std::make_unique<ObstacleAvoidance>(*inst->obstacles_, scene.avoidanceParams());
      inst->chain_->add(inst->avoidance_.get());
    }
    flock.setDemandSource(inst->chain_.get());
    flock.setSteering(scene.simulation.steering == SceneSteering::kKinematic ? Steering::kKinematic
                                                                             : Steering::kTorque);
  }

  // Spawns: per bird, position draws then one heading draw, flocks in file order.
  std::mt19937_64 rng(scene.simulation.seed);
  for (const FlockSpawn& f : scene.flocks) {
    for (std::int64_t b = 0; b < f.count; ++b) {
      Vec3 offset;
      if (f.shape == SpawnShape::kBall) {
        do {
          offset = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        } while (offset.squaredNorm() > 1.0);
        offset *= f.radius;
      } else {
        offset = Vec3(uniform(rng, -0.5, 0.5) * f.size.x(), uniform(rng, -0.5, 0.5) * f.size.y(),
                      uniform(rng, -0.5, 0.5) * f.size.z());
      }
      const double heading = radians(f.heading + uniform(rng, -0.5, 0.5) * f.heading_spread);
      const Vec3 velocity = f.speed * Vec3(std::cos(heading), 0.0, std::sin(heading));
      flock.addBird({box.wrapped(f.center + offset), velocity});
    }
  }

  // Predators: a flock of their own, flown by the hunter (and avoiding obstacles too); the prey
  // flies away from them. The prey flock was constructed first, so its hook runs first.
  if (!scene.predators.empty()) {
    inst->predators_ = std::make_unique<Flock>(world, scene.predatorFlightParams(), w.wind);
    Flock& predators = *inst->predators_;
    predators.setPeriodicBox(box);
    inst->hunter_ = std::make_unique<Hunter>(flock, scene.hunt, box);
    inst->predator_chain_ = std::make_unique<DemandChain>(inst->hunter_.get());
    if (!scene.obstacles.empty()) {
      inst->predator_avoidance_ =
          std::make_unique<ObstacleAvoidance>(*inst->obstacles_, scene.avoidanceParams());
      inst->predator_chain_->add(inst->predator_avoidance_.get());
    }
    predators.setDemandSource(inst->predator_chain_.get());
    for (const PredatorSpawn& p : scene.predators) {
      const double heading = radians(p.heading);
      predators.addBird(
          {box.wrapped(p.position), p.speed * Vec3(std::cos(heading), 0.0, std::sin(heading))});
    }
    if (inst->chain_) {
      inst->escape_ = std::make_unique<PredatorEscape>(&predators, scene.escapeParams(), box);
      inst->chain_->add(inst->escape_.get());
    }
  }
  return inst;
}

std::unique_ptr<SceneInstance> addSceneToWorld(btDiscreteDynamicsWorld& world,
                                               const std::filesystem::path& path, int threads) {
  return addSceneToWorld(world, loadScene(path), threads);
}

template <class Self, class Visit>
void SceneInstance::forEachPart(Self& m, Visit&& visit) {
  visit(m.perception_.get());
  visit(m.reynolds_.get());
  visit(m.avoidance_.get());
  visit(m.predator_avoidance_.get());
  visit(m.escape_.get());
  visit(m.hunter_.get());
  visit(m.flock_.get());
  visit(m.predators_.get());
}

void SceneInstance::saveState(StateWriter& out) const {
  out.section("SCNE");
  forEachPart(*this, [&](const auto* part) {
    out.put(std::uint8_t(part != nullptr));
    if (part) part->saveState(out);
  });
}

void SceneInstance::loadState(StateReader& in) {
  in.section("SCNE");
  forEachPart(*this, [&](auto* part) {
    if (in.get<std::uint8_t>() != (part != nullptr)) {
      throw CheckpointError(in.what() +
                            ": the checkpoint's scene has other parts (perception, obstacles, "
                            "predators) than this one: it belongs to another scene");
    }
    if (part) part->loadState(in);
  });
}

}  // namespace flock2
