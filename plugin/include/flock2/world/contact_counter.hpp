#pragma once
// Counting the collisions birds still have with obstacles and the ground.

#include <cstdint>
#include <vector>

#include "flock2/io/state_stream.hpp"

class btDispatcher;

namespace flock2 {

class Flock;
class ObstacleField;

/// Contact events between a flock's birds and an obstacle field's bodies, from Bullet's contact
/// manifolds: a bird touching an obstacle (a contact point at distance <= 0) in a substep where
/// it did not touch one in the previous counted substep is one collision. Obstacles marked
/// not avoided (the ground) are counted apart.
///
/// When: call update() once after every stepSimulation() substep (between steps, never while
/// the world steps); it only reads the dispatcher's manifolds.
class ContactCounter {
 public:
  ContactCounter(const Flock& flock, const ObstacleField& field);

  /// Reads the manifolds of the last substep and counts new contacts (Bullet offers no const
  /// access to them; nothing is changed).
  void update(btDispatcher& dispatcher);

  long obstacleCollisions() const { return obstacle_events_; }  ///< with avoided obstacles
  long groundCollisions() const { return ground_events_; }      ///< with the others (ground)
  /// Birds touching an avoided obstacle in the last substep.
  long touchingObstacles() const { return touching_obstacles_; }
  /// Checkpoints: which birds touched what in the last substep, and the counts so far.
  void saveState(StateWriter& out) const;
  /// See saveState().
  void loadState(StateReader& in);

 private:
  const Flock& flock_;
  const ObstacleField& field_;
  std::vector<std::uint8_t> previous_, current_;  // per bird: bit 0 obstacle, bit 1 ground
  long obstacle_events_ = 0, ground_events_ = 0, touching_obstacles_ = 0;
};

}  // namespace flock2
