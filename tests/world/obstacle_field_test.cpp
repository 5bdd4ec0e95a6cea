// Obstacles: ray and distance queries, and avoidance flown in Bullet.
#include "flock2/world/obstacle_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bullet/test_world.hpp"
#include "flock2/bullet/demand_chain.hpp"
#include "flock2/bullet/flock.hpp"
#include "flock2/world/contact_counter.hpp"
#include "flock2/world/obstacle_avoidance.hpp"

namespace flock2 {
namespace {

constexpr double kDt = 0.005;  // Appendix A time step [s]

ObstacleShape box(const Vec3& size) {
  ObstacleShape s;
  s.kind = ObstacleShape::Kind::kBox;
  s.size = size;
  return s;
}

TEST(PointTriangleDistance, MatchesTheGeometryOfEachRegion) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_NEAR(pointTriangleDistance(Vec3(0.5, 0.5, 3), a, b, c), 3.0, 1e-12);         // face
  EXPECT_NEAR(pointTriangleDistance(Vec3(-3, -4, 0), a, b, c), 5.0, 1e-12);           // vertex a
  EXPECT_NEAR(pointTriangleDistance(Vec3(1, -2, 0), a, b, c), 2.0, 1e-12);            // edge ab
  EXPECT_NEAR(pointTriangleDistance(Vec3(2, 2, 0), a, b, c), std::sqrt(2.0), 1e-12);  // edge bc
  EXPECT_NEAR(pointTriangleDistance(Vec3(5, 0, 0), a, b, c), 3.0, 1e-12);             // vertex b
}

TEST(ObstacleField, RaysAndDistancesSeeEveryShapeWhereItIs) {
  testing::TestWorld w;
  ObstacleField field(w.world);
  field.add(box(Vec3(2, 10, 10)), {Vec3(20, 0, 0), Quat::Identity()});  // face at x = 19
  ObstacleShape sphere;
  sphere.kind = ObstacleShape::Kind::kSphere;
  sphere.radius = 3;
  field.add(sphere, {Vec3(0, 0, 30), Quat::Identity()});
  ObstacleShape cylinder;
  cylinder.kind = ObstacleShape::Kind::kCylinder;
  cylinder.radius = 2, cylinder.height = 10;
  // Lying along x after a 90 degree turn about z.
  field.add(cylinder, {Vec3(0, 40, 0), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()))});
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {-5, 0, -5, 5, 0, -5, 5, 0, 5, -5, 0, 5};  // a 10 m square at y = 0
  mesh->indices = {0, 2, 1, 0, 3, 2};
  ObstacleShape floor;
  floor.kind = ObstacleShape::Kind::kMesh;
  floor.mesh = mesh;
  field.add(floor, {Vec3(0, -20, 0), Quat::Identity()});

  const auto wall = field.castRay(Vec3(0, 0, 0), Vec3(30, 0, 0));
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->distance, 19.0, 1e-3);
  EXPECT_NEAR(wall->normal.x(), -1.0, 1e-5);
  EXPECT_EQ(wall->obstacle, 0u);
  const auto ball = field.castRay(Vec3(0, 0, 0), Vec3(0, 0, 40));
  ASSERT_TRUE(ball);
  EXPECT_NEAR(ball->distance, 27.0, 1e-2);
  const auto ground = field.castRay(Vec3(1, 0, 1), Vec3(1, -30, 1));
  ASSERT_TRUE(ground);
  EXPECT_NEAR(ground->distance, 20.0, 1e-3);
  EXPECT_NEAR(ground->normal.y(), 1.0, 1e-5);
  EXPECT_FALSE(field.castRay(Vec3(0, 0, 0), Vec3(18, 0, 0)));  // stops short of the wall

  EXPECT_NEAR(field.surfaceDistance(Vec3(15, 0, 0), 100), 4.0, 1e-9);
  EXPECT_NEAR(field.surfaceDistance(Vec3(0, 0, 25), 100), 2.0, 1e-9);
  EXPECT_NEAR(field.surfaceDistance(Vec3(4, 45, 0), 100), 3.0, 1e-9);  // beside the cylinder
  EXPECT_NEAR(field.surfaceDistance(Vec3(0, 40, 9), 100), 7.0, 1e-9);
  EXPECT_NEAR(field.surfaceDistance(Vec3(2, -17, 1), 100), 3.0, 1e-6);  // above the mesh
  EXPECT_EQ(field.surfaceDistance(Vec3(0, 100, 0), 10), 10);            // nothing within 10 m
}

// A bird flying at a wall, with and without avoidance: new contacts and its closest approach.
struct WallRun {
  long contacts = 0;
  double closest = 1e9;
  Vec3 final_velocity = Vec3::Zero();
};

WallRun flyAtWall(double strength, double seconds) {
  testing::TestWorld w;
  ObstacleField field(w.world);
  field.add(box(Vec3(2, 120, 60)), {Vec3(31, 60, 0), Quat::Identity()});  // face at x = 30
  Flock flock(w.world, FlightParams{});
  ObstacleAvoidanceParams params;
  params.strength = strength;
  ObstacleAvoidance avoidance(field, params);
  DemandChain chain(nullptr);
  chain.add(&avoidance);
  flock.setDemandSource(&chain);
  flock.addBird({Vec3(0, 50, 0), Vec3(10, 0, 0)});
  ContactCounter counter(flock, field);
  WallRun run;
  for (int i = 0; i < int(seconds / kDt); ++i) {
    w.world.stepSimulation(btScalar(kDt), 1, btScalar(kDt));
    counter.update(w.dispatcher);
    const btVector3 p = flock.body(0).getCenterOfMassPosition();
    run.closest = std::min(run.closest, field.surfaceDistance(Vec3(p.x(), p.y(), p.z()), 1e3));
  }
  run.contacts = counter.obstacleCollisions();
  const btVector3 v = flock.body(0).getLinearVelocity();
  run.final_velocity = Vec3(v.x(), v.y(), v.z());
  return run;
}

TEST(ObstacleAvoidance, ABirdFlyingStraightAtAWallTurnsAwayWithoutTouchingIt) {
  const WallRun avoid = flyAtWall(1.0, 8.0);
  const WallRun blind = flyAtWall(0.0, 8.0);
  std::printf(
      "[measured] wall head-on: avoidance closest %.2f m, %ld contacts, final v "
      "(%.2f, %.2f, %.2f) m/s; without: closest %.2f m, %ld contacts\n",
      avoid.closest, avoid.contacts, avoid.final_velocity.x(), avoid.final_velocity.y(),
      avoid.final_velocity.z(), blind.closest, blind.contacts);
  EXPECT_EQ(avoid.contacts, 0);
  EXPECT_GT(avoid.closest, 1.0);             // never within 1 m of the face
  EXPECT_LT(avoid.final_velocity.x(), 1.0);  // turned more than 84 degrees off the wall
  EXPECT_GE(blind.contacts, 1);              // the same bird without avoidance hits it
  EXPECT_LT(blind.closest, 0.11);            // its 0.1 m sphere touches the face
}

}  // namespace
}  // namespace flock2
