#include "flock2/render/scene_renderer.hpp"

#include <btBulletCollisionCommon.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "flock2/bullet/flock.hpp"
#include "flock2/scene/scene_schema.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/social/flock2_perception.hpp"

namespace flock2 {
namespace {

const Colour kBird{0.10f, 0.10f, 0.12f};      // plain birds: near black
const Colour kBoundary{1.00f, 0.55f, 0.05f};  // the paper's orange (Fig. 3)
const Colour kReacting{0.85f, 0.08f, 0.08f};
const Colour kPredator{0.45f, 0.30f, 0.18f};
const Colour kObstacle{0.62f, 0.60f, 0.56f};

Eigen::Matrix4d matrixOf(const btTransform& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = b[r][c];
    m(r, 3) = t.getOrigin()[r];
  }
  return m;
}

}  // namespace

SceneRenderer::SceneRenderer(const btCollisionWorld& world, const SceneInstance& scene,
                             const RenderSettings& settings)
    : world_(world),
      scene_(scene),
      settings_(settings),
      renderer_(int(settings.width), int(settings.height), int(settings.samples)) {
  bird_mesh_ = renderer_.upload(loadTriangleMesh(settings.bird_mesh));
  if (scene.predators())
    predator_mesh_ = renderer_.upload(loadTriangleMesh(settings.predator_mesh));
  // Every collision object that is not a bird or the ground: obstacles and the caller's bodies.
  ShapeMeshCache cache;
  std::map<const btCollisionShape*, int> uploaded;
  const btCollisionObject* ground = scene.ground();
  for (int i = 0; i < world.getNumCollisionObjects(); ++i) {
    const btCollisionObject* o = world.getCollisionObjectArray()[i];
    const btBroadphaseProxy* proxy = o->getBroadphaseHandle();
    if (o == ground || (proxy && proxy->m_collisionFilterGroup == kBirdGroup)) continue;
    const btCollisionShape* shape = o->getCollisionShape();
    auto [it, fresh] = uploaded.try_emplace(shape, -1);
    if (fresh) {
      const TriangleMesh& mesh = cache.of(*shape);
      if (!mesh.indices.empty()) it->second = renderer_.upload(mesh);
    }
    if (it->second >= 0)
      statics_.push_back({it->second, matrixOf(o->getWorldTransform()), kObstacle});
  }
}

SceneRenderer::~SceneRenderer() = default;

Camera SceneRenderer::cameraAt(double time) const {
  Camera c;
  c.fov = settings_.fov;
  if (settings_.camera == CameraMode::kFixed) {
    c.position = settings_.position;
    c.target = settings_.target;
    return c;
  }
  c.target = centroid_;
  if (settings_.camera == CameraMode::kOrbit) {
    const double a = 2 * kPi * time / settings_.orbit_period;
    c.position = centroid_ + Vec3(settings_.distance * std::cos(a), settings_.elevation,
                                  settings_.distance * std::sin(a));
  } else {  // follow: behind the flock along its mean horizontal velocity
    c.position = centroid_ - settings_.distance * heading_ + Vec3(0, settings_.elevation, 0);
  }
  return c;
}

Image SceneRenderer::render(double time) {
  const Flock& flock = scene_.flock();
  flock.readState(birds_);
  const PeriodicBox box = scene_.scene().periodicBox();
  centroid_ = flockCentroid(birds_.position, box);
  Vec3 v = Vec3::Zero();
  for (const Vec3& u : birds_.velocity) v += u;
  if (Vec3(v.x(), 0, v.z()).squaredNorm() > 1e-12) heading_ = Vec3(v.x(), 0, v.z()).normalized();
  // Each bird at its periodic image nearest the centroid, so a flock on a seam stays whole.
  const std::size_t n = birds_.size();
  bird_positions_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    bird_positions_[i] = centroid_ + box.displacement(centroid_, birds_.position[i]);
  bird_colours_.assign(n, kBird);
  const RenderColour mode = settings_.colour;
  if (mode == RenderColour::kBoundary) {
    const auto active = scene_.boundaryActive();
    for (std::size_t i = 0; i < n && i < active.size(); ++i)
      if (active[i]) bird_colours_[i] = kBoundary;
  } else if (mode == RenderColour::kReacting && scene_.escape()) {
    const auto reacting = scene_.escape()->reacting();
    for (std::size_t i = 0; i < n && i < reacting.size(); ++i)
      if (reacting[i]) bird_colours_[i] = kReacting;
  } else if (mode == RenderColour::kBank) {
    const double bank_max = radians(settings_.bank_max);
    for (std::size_t i = 0; i < n; ++i) {
      const double bank = bankAngleOf(BodyFrame::of(birds_.orientation[i]));
      bird_colours_[i] = divergingColour(0.5 + 0.5 * bank / bank_max);
    }
  } else if (mode == RenderColour::kAcceleration) {
    for (std::size_t i = 0; i < n; ++i) {
      bird_colours_[i] =
          rampColour(flock.telemetry(i).angular_acceleration.norm() / settings_.acceleration_max);
    }
  }
  RenderFrame frame;
  camera_ = cameraAt(time);
  frame.camera = camera_;
  frame.ground = scene_.scene().world.ground;
  frame.ground_height = scene_.scene().world.ground_height;
  frame.statics = statics_;
  const BirdLook look = settings_.look == RenderLook::kDart ? BirdLook::kDart : BirdLook::kMesh;
  frame.groups.push_back({bird_mesh_, look, float(settings_.bird_scale), bird_positions_,
                          birds_.orientation, bird_colours_});
  const std::vector<Colour> predator_colour = {kPredator};
  if (const Flock* predators = scene_.predators()) {
    predators->readState(predators_);
    predator_positions_.resize(predators_.size());
    for (std::size_t k = 0; k < predators_.size(); ++k) {
      predator_positions_[k] = centroid_ + box.displacement(centroid_, predators_.position[k]);
    }
    frame.groups.push_back({predator_mesh_, BirdLook::kMesh, float(settings_.bird_scale),
                            predator_positions_, predators_.orientation, predator_colour});
  }
  Image image = renderer_.render(frame);
  const int scale = std::max(1, image.height / 240);
  char label[96];
  std::snprintf(label, sizeof label, "t %.2f s  %zu birds  %s", time, n, nameOf(mode));
  drawLabel(image, 4 * scale, 4 * scale, label, scale, Colour(0.1f, 0.1f, 0.1f));
  if (mode == RenderColour::kAcceleration)
    drawRampLegend(image, 0.0, settings_.acceleration_max, "rad/s^2");
  if (mode == RenderColour::kBank)
    drawRampLegend(image, -settings_.bank_max, settings_.bank_max, "deg", divergingColour);
  return image;
}

}  // namespace flock2
