#include "flock2/bullet/flock.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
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
  const std::size_t n = bodies_.size() + 1;
  body->setUserPointer(this);                   // the neighbour search's flock tag
  body->setUserIndex(static_cast<int>(n - 1));  // the bird's index in this flock
  world_.addRigidBody(body.get(), kBirdGroup, btBroadphaseProxy::AllFilter & ~kBirdGroup);
  bodies_.push_back(std::move(body));

  snapshot_.resize(n);
  previous_angular_velocity_.resize(n, Vec3::Zero());
  demands_.resize(n);
  social_forces_.resize(n, Vec3::Zero());
  bad_.resize(n, 0);
  proxies_.resize(n, nullptr);
  telemetry_.resize(n);
  if (search_) neighbourhood_.resize(n);
  if (source_) source_->resize(n);
  if (force_source_) force_source_->resize(n);
  return n - 1;
}

void Flock::enableNeighbourSearch(const NeighbourParams& params) {
  search_ = std::make_unique<BroadphaseNeighbourSearch>(*world_.getBroadphase(), params, box_);
  neighbourhood_.resize(bodies_.size());
}

void Flock::setPeriodicBox(const PeriodicBox& box) {
  box_ = box;
  if (search_) enableNeighbourSearch(search_->params());
}

std::string FlockFault::message() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "non-finite %s of bird %zu at step %ld (t = %.4g s)", quantity,
                bird, substep, time);
  return buf;
}

void Flock::readState(FlockSnapshot& out) const {
  if (out.size() != bodies_.size()) out.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const btRigidBody& b = *bodies_[i];
    out.position[i] = detail::toEigen(b.getCenterOfMassPosition());
    out.velocity[i] = detail::toEigen(b.getLinearVelocity());
    out.orientation[i] = detail::toEigen(b.getOrientation()).normalized();
    out.angular_velocity[i] = detail::toEigen(b.getAngularVelocity());
  }
}

void Flock::saveState(StateWriter& out) const {
  out.section("FLCK");
  out.put(std::uint64_t(bodies_.size()));
  out.putValues(previous_angular_velocity_);
  // The snapshot of the last substep: what other flocks' terms read of this one before it
  // gathers again (the prey's escape term sees the predators as they were).
  out.putValues(snapshot_.position);
  out.putValues(snapshot_.velocity);
  out.putValues(snapshot_.orientation);
  out.putValues(snapshot_.angular_velocity);
  out.put(std::int64_t(substeps_));
  out.put(time_);
  out.put(std::uint8_t(search_ != nullptr));
  if (search_) search_->saveState(out);
}

void Flock::loadState(StateReader& in) {
  in.section("FLCK");
  const auto birds = in.get<std::uint64_t>();
  if (birds != bodies_.size()) {
    throw CheckpointError(in.what() + ": the checkpoint has a flock of " + std::to_string(birds) +
                          " birds, this one " + std::to_string(bodies_.size()));
  }
  in.getValues(previous_angular_velocity_);
  in.getValues(snapshot_.position);
  in.getValues(snapshot_.velocity);
  in.getValues(snapshot_.orientation);
  in.getValues(snapshot_.angular_velocity);
  substeps_ = long(in.get<std::int64_t>());
  in.get(time_);
  if (in.get<std::uint8_t>() != (search_ != nullptr))
    throw CheckpointError(in.what() +
                          ": corrupt checkpoint: neighbour search on in one, off in the other");
  if (search_) search_->loadState(in);
}

void Flock::onSubstep(void* self, float dt) {
  static_cast<Flock*>(self)->substep(double(dt));
}

namespace {

// Adds the seconds since `start` to `total` and restarts the clock.
void lap(std::chrono::steady_clock::time_point& start, double& total) {
  const auto now = std::chrono::steady_clock::now();
  total += std::chrono::duration<double>(now - start).count();
  start = now;
}

}  // namespace

void Flock::substep(double dt) {
  auto clock = std::chrono::steady_clock::now();
  wrapIntoBox();
  lap(clock, times_.wrap);
  gather();
  lap(clock, times_.gather);
  if (search_) search_->search(snapshot_, proxies_, dt, neighbourhood_, threads_);
  lap(clock, times_.neighbours);
  perceive(dt);
  lap(clock, times_.perceive);
  flyAndApply(dt);
  recordFault();
  lap(clock, times_.fly);
  ++substeps_;
  time_ += dt;
}

// Birds that left through a wrapped face re-enter through the opposite one.
void Flock::wrapIntoBox() {
  if (!box_.wraps()) return;
  for (const auto& body : bodies_) {
    btRigidBody& b = *body;
    const Vec3 p = detail::toEigen(b.getCenterOfMassPosition());
    const Vec3 w = box_.wrapped(p);
    if (w == p) continue;
    btTransform t = b.getCenterOfMassTransform();
    t.setOrigin(detail::toBullet(w));
    b.setCenterOfMassTransform(t);
    world_.updateSingleAabb(&b);
  }
}

// Bullet bodies -> snapshot (and each body's broadphase proxy, for the neighbour search).
void Flock::gather() {
  const std::int64_t n = std::int64_t(bodies_.size());
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const btRigidBody& b = *bodies_[i];
    snapshot_.position[i] = detail::toEigen(b.getCenterOfMassPosition());
    snapshot_.velocity[i] = detail::toEigen(b.getLinearVelocity());
    snapshot_.orientation[i] = detail::toEigen(b.getOrientation()).normalized();
    snapshot_.angular_velocity[i] = detail::toEigen(b.getAngularVelocity());
    proxies_[i] = b.getBroadphaseHandle();
  }
}

// This substep's turn demands (or, for the Reynolds baseline, social forces).
void Flock::perceive(double dt) {
  const SubstepView view{snapshot_, search_ ? &neighbourhood_ : nullptr, time_, dt, threads_};
  if (steering_ == Steering::kForces) {
    if (force_source_) {
      force_source_->computeForces(view, social_forces_);
    } else {
      std::fill(social_forces_.begin(), social_forces_.end(), Vec3::Zero());
    }
  } else if (source_) {
    source_->computeDemands(view, demands_);
  } else {
    std::fill(demands_.begin(), demands_.end(), TurnDemand{});
  }
}

// Each bird's force and torque from its flight model (flight/flight_step.hpp), applied to its
// body unless something in it is not finite.
void Flock::flyAndApply(double dt) {
  const std::int64_t n = std::int64_t(bodies_.size());
  const bool first = substeps_ == 0;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    BirdTelemetry& t = telemetry_[i];
    btRigidBody& b = *bodies_[i];
    BodyState state = snapshot_.state(i);
    t.demand = demands_[i];
    t.angular_acceleration =
        first ? Vec3::Zero()
              : Vec3((snapshot_.angular_velocity[i] - previous_angular_velocity_[i]) / dt);
    previous_angular_velocity_[i] = snapshot_.angular_velocity[i];
    switch (steering_) {
      case Steering::kForces: {
        t.social_force = social_forces_[i];
        const ForceFlight f = flyByForce(model_, state, social_forces_[i], force_min_speed_, dt);
        t.flight = f.flight;
        t.speed_force = f.speed_force;
        break;
      }
      case Steering::kKinematic:
        state.velocity = kinematicVelocity(model_, state, demands_[i], dt);
        b.setLinearVelocity(detail::toBullet(state.velocity));
        t.flight = fly(model_, state, TurnDemand{}, wind_, dt);
        break;
      case Steering::kTorque:
        t.flight = fly(model_, state, demands_[i], wind_, dt);
        break;
    }
    t.velocity = state.velocity;
    // Non-finite guard: state first, then what the flock computed.
    const std::uint8_t bad = !snapshot_.position[i].allFinite()               ? 1
                             : !snapshot_.velocity[i].allFinite()             ? 2
                             : !snapshot_.orientation[i].coeffs().allFinite() ? 3
                             : !snapshot_.angular_velocity[i].allFinite()     ? 4
                             : !t.flight.force.allFinite()                    ? 5
                             : !t.flight.torque.allFinite()                   ? 6
                                                                              : 0;
    bad_[i] = bad;
    b.clearForces();
    if (bad == 0) {
      b.applyCentralForce(detail::toBullet(t.flight.force));
      b.applyTorque(detail::toBullet(t.flight.torque));
    }
  }
}

// The first non-finite bird of this substep, if none was met before.
void Flock::recordFault() {
  if (fault_.set) return;
  static const char* kQuantity[] = {
      "", "position", "velocity", "orientation", "angular velocity", "force", "torque"};
  for (std::size_t i = 0; i < bad_.size(); ++i) {
    if (bad_[i] == 0) continue;
    fault_ = {true, i, substeps_, time_, kQuantity[bad_[i]]};
    return;
  }
}

}  // namespace flock2
