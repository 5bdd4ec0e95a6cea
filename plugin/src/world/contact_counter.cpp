#include "flock2/world/contact_counter.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <string>

#include "flock2/bullet/flock.hpp"
#include "flock2/world/obstacle_field.hpp"

namespace flock2 {

ContactCounter::ContactCounter(const Flock& flock, const ObstacleField& field)
    : flock_(flock), field_(field) {}

void ContactCounter::update(btDispatcher& dispatcher) {
  if (previous_.size() != flock_.size()) {  // set-up
    previous_.assign(flock_.size(), 0);
    current_.assign(flock_.size(), 0);
  }
  std::fill(current_.begin(), current_.end(), 0);
  const int manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
    bool touching = false;
    for (int c = 0; c < pm->getNumContacts() && !touching; ++c) {
      touching = pm->getContactPoint(c).getDistance() <= 0;
    }
    if (!touching) continue;
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    if (b->getUserPointer() == &flock_) std::swap(a, b);
    if (a->getUserPointer() != &flock_) continue;
    std::size_t obstacle = 0;
    if (!field_.contains(b, &obstacle)) continue;
    const int bird = a->getUserIndex();
    if (bird < 0 || std::size_t(bird) >= current_.size()) continue;
    current_[std::size_t(bird)] |= field_.avoided(obstacle) ? 1 : 2;
  }
  touching_obstacles_ = 0;
  for (std::size_t i = 0; i < current_.size(); ++i) {
    const std::uint8_t fresh = current_[i] & ~previous_[i];
    obstacle_events_ += fresh & 1;
    ground_events_ += (fresh >> 1) & 1;
    touching_obstacles_ += current_[i] & 1;
  }
  std::swap(previous_, current_);
}

void ContactCounter::saveState(StateWriter& out) const {
  out.section("CONT");
  out.putVector(previous_);
  out.putVector(current_);
  for (const long v : {obstacle_events_, ground_events_, touching_obstacles_})
    out.put(std::int64_t(v));
}

void ContactCounter::loadState(StateReader& in) {
  in.section("CONT");
  in.getVector(previous_);
  in.getVector(current_);
  if (previous_.size() != current_.size() ||
      (!previous_.empty() && previous_.size() != flock_.size())) {
    throw CheckpointError(in.what() + ": corrupt checkpoint: contact flags for " +
                          std::to_string(previous_.size()) + " birds, the flock has " +
                          std::to_string(flock_.size()));
  }
  for (long* v : {&obstacle_events_, &ground_events_, &touching_obstacles_})
    *v = long(in.get<std::int64_t>());
}

}  // namespace flock2
