#include "flock2/bullet/flock.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "convert.hpp"
#include "tick_hook.hpp"

namespace flock2 {
namespace {

// Collision sphere of a bird [m]: the starling's body, about 0.2 m long (ours). Birds touch
// only obstacles and ground; the inertia comes from FlightParams, not from this shape.
constexpr btScalar kBirdRadius = 0.1f;

}  // namespace

Flock::Flock(btDiscreteDynamicsWorld& world, const FlightParams& params, const Vec3& wind)
    : world_(world), model_(params), wind_(wind), shape_(new btSphereShape(kBirdRadius)) {
  detail::attachPreTick(world_, this, &Flock::onSubstep);
}

Flock::~Flock() {
  detail::detachPreTick(world_, this);
  for (auto& body : bodies_) world_.removeRigidBody(body.get());
}

std::size_t Flock::addBird(const BirdSpawn& spawn) {
  const double speed = spawn.velocity.norm();
  if (!(speed > 0) || std::abs(spawn.velocity.y()) >= speed * (1.0 - 1e-9)) {
    throw std::invalid_argument("addBird: the spawn velocity must be non-zero and not vertical");
  }
  const FlightParams& p = model_.params();
  const Vec3& inertia = model_.inertiaDiagonal();
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(p.mass), nullptr, shape_.get(),
                                                detail::toBullet(inertia));
  info.m_startWorldTransform.setOrigin(detail::toBullet(spawn.position));
  info.m_startWorldTransform.setRotation(detail::toBullet(levelOrientation(spawn.velocity)));
  auto body = std::make_unique<btRigidBody>(info);
  body->setFlags(body->getFlags() | BT_DISABLE_WORLD_GRAVITY);  // keep the gyroscopic flag
  body->setGravity(btVector3(0, 0, 0));
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setLinearVelocity(detail::toBullet(spawn.velocity));
  world_.addRigidBody(body.get(), kBirdGroup, btBroadphaseProxy::AllFilter & ~kBirdGroup);
  bodies_.push_back(std::move(body));

  const std::size_t n = bodies_.size();
  snapshot_.resize(n);
  previous_angular_velocity_.resize(n, Vec3::Zero());
  demands_.resize(n);
  telemetry_.resize(n);
  return n - 1;
}

void Flock::onSubstep(void* self, float dt) { static_cast<Flock*>(self)->substep(double(dt)); }

void Flock::substep(double dt) {
  const std::size_t n = bodies_.size();
  // gather: Bullet bodies -> snapshot.
  for (std::size_t i = 0; i < n; ++i) {
    const btRigidBody& b = *bodies_[i];
    snapshot_.position[i] = detail::toEigen(b.getCenterOfMassPosition());
    snapshot_.velocity[i] = detail::toEigen(b.getLinearVelocity());
    snapshot_.orientation[i] = detail::toEigen(b.getOrientation()).normalized();
    snapshot_.angular_velocity[i] = detail::toEigen(b.getAngularVelocity());
  }
  // perceive: turn demands for this substep.
  if (source_) {
    source_->computeDemands(snapshot_, time_, dt, demands_);
  } else {
    std::fill(demands_.begin(), demands_.end(), TurnDemand{});
  }
  // fly and apply.
  for (std::size_t i = 0; i < n; ++i) {
    BirdTelemetry& t = telemetry_[i];
    t.demand = demands_[i];
    t.flight = fly(model_, snapshot_.state(i), demands_[i], wind_, dt);
    t.angular_acceleration =
        substeps_ > 0 ? Vec3((snapshot_.angular_velocity[i] - previous_angular_velocity_[i]) / dt)
                      : Vec3::Zero();
    previous_angular_velocity_[i] = snapshot_.angular_velocity[i];
    btRigidBody& b = *bodies_[i];
    b.clearForces();
    b.applyCentralForce(detail::toBullet(t.flight.force));
    b.applyTorque(detail::toBullet(t.flight.torque));
  }
  ++substeps_;
  time_ += dt;
}

}  // namespace flock2
