// The broadphase search against a brute-force reference.
#include "flock2/bullet/broadphase_neighbours.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "bullet/test_world.hpp"
#include "flock2/bullet/flock.hpp"

namespace flock2 {
namespace {

// Every pair, the same visibility rule, then a full sort by (d^2, index).
Neighbourhood bruteForce(const FlockSnapshot& s, const NeighbourParams& p, const PeriodicBox& box) {
  Neighbourhood out;
  out.resize(s.size());
  const double c = p.field_of_view >= 2 * M_PI ? -1.0 : std::cos(0.5 * p.field_of_view);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 f = s.orientation[i] * Vec3::UnitX();
    std::vector<std::pair<double, int>> seen;
    Vec3 offset = Vec3::Zero();
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (j == i) continue;
      const Vec3 d = box.displacement(s.position[i], s.position[j]);
      if (isVisible(f, d, d.squaredNorm(), p.radius * p.radius, c)) {
        seen.emplace_back(d.squaredNorm(), int(j));
        offset += d;
      }
    }
    if (!seen.empty()) out.visible_offset[i] = offset / double(seen.size());
    std::sort(seen.begin(), seen.end());
    out.visible[i] = p.count_cap > 0 ? std::min(int(seen.size()), p.count_cap) : int(seen.size());
    out.count[i] = std::int8_t(std::min<std::size_t>(seen.size(), p.neighbours));
    for (int m = 0; m < out.count[i]; ++m) out.nearest[i][m] = seen[m].second;
  }
  return out;
}

void expectSame(const Neighbourhood& a, const Neighbourhood& b, int cap, int& compared_links) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.visible[i], b.visible[i]) << "bird " << i;
    ASSERT_EQ(a.count[i], b.count[i]) << "bird " << i;
    // The mean offset to the visible birds is complete whenever the count did not reach a cap
    // (a is the search, b the brute force, which always sees every bird).
    if (cap == 0 || a.visible[i] < cap) {
      ASSERT_LT((a.visible_offset[i] - b.visible_offset[i]).norm(), 1e-9) << "bird " << i;
    }
    for (int m = 0; m < a.count[i]; ++m) ASSERT_EQ(a.nearest[i][m], b.nearest[i][m]) << i;
    compared_links += a.count[i];
  }
}

TEST(BroadphaseNeighbours, AgreesExactlyWithBruteForceIncludingSeamsAndTheRadius) {
  PeriodicBox box;
  box.min = Vec3(-30, 0, -30);
  box.max = Vec3(30, 60, 30);
  box.wrap_x = box.wrap_z = true;
  // 7 neighbours, R = 10 m, fov 290 degrees; n_i counted in full, then capped at B = 20 (the
  // capped search first tries a smaller radius and must give the same answer).
  for (const auto& [threads, cap] :
       {std::pair{1, 0}, std::pair{2, 0}, std::pair{1, 20}, std::pair{2, 20}}) {
    NeighbourParams params;
    params.count_cap = cap;
    params.visible_offset = true;
    testing::TestWorld w;
    Flock flock(w.world, FlightParams{});
    flock.setPeriodicBox(box);
    flock.enableNeighbourSearch(params);
    flock.setThreads(threads);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    auto random_velocity = [&] {
      Vec3 v(u(rng), 0.3 * u(rng), u(rng));
      return Vec3(10 * v.normalized());
    };
    for (int i = 0; i < 1500; ++i) {
      flock.addBird({Vec3(30 * u(rng), 30 + 28 * u(rng), 30 * u(rng)), random_velocity()});
    }
    // A dense clump (where the capped search's small first radius suffices), birds on both
    // sides of the seams, a corner, and pairs exactly R apart (also across a seam).
    for (int i = 0; i < 400; ++i) {
      flock.addBird({Vec3(5 * u(rng), 30 + 5 * u(rng), 5 * u(rng)), random_velocity()});
    }
    const Vec3 east(10, 0, 0);
    flock.addBird({Vec3(29.999, 20, 0), east});
    flock.addBird({Vec3(-29.999, 20, 0.5), east});
    flock.addBird({Vec3(29.5, 40, 29.5), east});
    flock.addBird({Vec3(-29.5, 40, -29.5), east});
    flock.addBird({Vec3(0, 10, 0), east});
    flock.addBird({Vec3(10, 10, 0), east});    // exactly R ahead
    flock.addBird({Vec3(-25, 50, 0), -east});  // exactly R across the x seam from the next
    flock.addBird({Vec3(25, 50, 0), east});
    int links = 0;
    for (int step = 0; step < 12; ++step) {
      w.world.stepSimulation(0.005f, 1, 0.005f);
      const FlockSnapshot& s = flock.snapshot();
      if (step == 0) {  // the first search really has pairs exactly R apart
        ASSERT_EQ(box.displacement(s.position[1904], s.position[1905]).squaredNorm(), 100.0);
        ASSERT_EQ(box.displacement(s.position[1907], s.position[1906]).squaredNorm(), 100.0);
      }
      expectSame(flock.neighbourhood(), bruteForce(s, params, box), cap, links);
    }
    EXPECT_GT(links, 12 * 1500 * 3);  // the configurations are dense enough to matter
  }
}

TEST(BroadphaseNeighbours, ASmallWrappedWorldAndAReAddedBodyStillAgree) {
  // The narrowest world allowed (2 R + 1 m): a block's query and its periodic images overlap,
  // so birds are reported through two images and must count once.
  PeriodicBox box;
  box.min = Vec3(-10.5, 0, -10.5);
  box.max = Vec3(10.5, 60, 10.5);
  box.wrap_x = box.wrap_z = true;
  NeighbourParams params;
  params.count_cap = 20;
  params.visible_offset = true;
  testing::TestWorld w;
  Flock flock(w.world, FlightParams{});
  flock.setPeriodicBox(box);
  flock.enableNeighbourSearch(params);
  flock.setThreads(2);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 600; ++i) {
    flock.addBird({Vec3(10.4 * u(rng), 30 + 25 * u(rng), 10.4 * u(rng)),
                   Vec3(10 * Vec3(u(rng), 0.2 * u(rng), u(rng)).normalized())});
  }
  int links = 0;
  for (int step = 0; step < 8; ++step) {
    if (step == 4) {
      // A caller takes a bird's body out of the world and puts it back: it gets a new
      // broadphase proxy, and the search must still recognise it.
      auto& body = const_cast<btRigidBody&>(flock.body(17));
      const auto* before = body.getBroadphaseHandle();
      const int group = before->m_collisionFilterGroup, mask = before->m_collisionFilterMask;
      const int id = before->m_uniqueId;
      w.world.removeRigidBody(&body);
      w.world.addRigidBody(&body, group, mask);
      ASSERT_NE(body.getBroadphaseHandle()->m_uniqueId, id);
    }
    w.world.stepSimulation(0.005f, 1, 0.005f);
    expectSame(flock.neighbourhood(), bruteForce(flock.snapshot(), params, box), params.count_cap,
               links);
  }
  EXPECT_GT(links, 8 * 600 * 5);
}

TEST(BroadphaseNeighbours, OtherFlocksAndStaticBodiesAreNotNeighbours) {
  testing::TestWorld w;
  btBoxShape ground_shape(btVector3(50, 1, 50));
  btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &ground_shape));
  ground.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 9, 0)));
  w.world.addRigidBody(&ground);
  Flock a(w.world, FlightParams{}), b(w.world, FlightParams{});
  a.enableNeighbourSearch({});
  b.enableNeighbourSearch({});
  a.addBird({Vec3(0, 10, 0), Vec3(10, 0, 0)});
  b.addBird({Vec3(2, 10, 0), Vec3(10, 0, 0)});
  a.addBird({Vec3(4, 10, 0), Vec3(10, 0, 0)});
  w.world.stepSimulation(0.005f, 1, 0.005f);
  EXPECT_EQ(a.neighbourhood().visible[0], 1);
  EXPECT_EQ(a.neighbourhood().nearest[0][0], 1);
  EXPECT_EQ(b.neighbourhood().visible[0], 0);
  w.world.removeRigidBody(&ground);
}

}  // namespace
}  // namespace flock2
