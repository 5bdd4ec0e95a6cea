#include "flock2/scene/scene.hpp"

#include <cmath>
#include <numbers>

namespace flock2 {

std::int64_t Scene::birdCount() const {
  std::int64_t n = 0;
  for (const FlockSpawn& f : flocks) n += f.count;
  return n;
}

FlightParams Scene::flightParams() const {
  FlightParams p = flight;
  p.stall_angle = radians(stall_angle_deg);
  p.air_density = world.air_density;  // one air and one gravity: [world]
  p.gravity = world.gravity;
  return p;
}

NeighbourParams Scene::neighbourParams() const {
  NeighbourParams p;
  p.neighbours = int(neighbours);
  p.radius = radius;
  p.field_of_view = radians(field_of_view_deg);
  return p;
}

SocialParams Scene::socialParams() const {
  SocialParams p = social;
  p.integrator.max_heading_error = radians(max_heading_error_deg);
  p.integrator.pitch_min = radians(pitch_target_min_deg);
  p.integrator.pitch_max = radians(pitch_target_max_deg);
  p.field_of_view = radians(field_of_view_deg);
  p.perception_delay_steps = int(std::lround(perception_delay / simulation.dt));
  return p;
}

PeriodicBox Scene::periodicBox() const {
  PeriodicBox b;
  b.min = world.min;
  b.max = world.max;
  b.wrap_x = b.wrap_z = world.wrap;
  return b;
}

AltitudeLimits Scene::altitudeLimits() const {
  return {world.ground ? world.ground_height : world.min.y(), world.max.y()};
}

FlightParams Scene::predatorFlightParams() const {
  FlightParams p = predator_flight;
  p.stall_angle = radians(predator_stall_angle_deg);
  p.air_density = world.air_density;
  p.gravity = world.gravity;
  return p;
}

ObstacleAvoidanceParams Scene::avoidanceParams() const {
  ObstacleAvoidanceParams p = avoidance;
  p.ray_angle = radians(avoidance_ray_angle_deg);
  return p;
}

PredatorEscapeParams Scene::escapeParams() const {
  PredatorEscapeParams p = escape;
  p.field_of_view = radians(escape_fov_deg);
  return p;
}

}  // namespace flock2
