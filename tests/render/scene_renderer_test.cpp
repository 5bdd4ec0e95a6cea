// The scene renderer's colour modes: "bank" paints a bird by its signed bank angle.
#include "flock2/render/scene_renderer.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "bullet/test_world.hpp"
#include "flock2/flight/body_state.hpp"
#include "flock2/render/offscreen_context.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"

namespace flock2 {
namespace {

// One bird 50 m up flying along +x, seen from its left and above by a fixed camera.
constexpr const char* kOneBird = R"(
[simulation]
duration = 1.0
settle_time = 0.5
[[flock]]
count = 1
radius = 0.01
center = [0.0, 50.0, 0.0]
heading_spread = 0.0
[render]
width = 160
height = 120
camera = "fixed"
position = [0.0, 56.0, -12.0]
target = [0.0, 50.0, 0.0]
bird_scale = 8.0
bank_max = 45.0
)";

// The bird's body, the world's only rigid body in the bird group.
btRigidBody& birdBody(btDiscreteDynamicsWorld& world) {
  for (int i = 0; i < world.getNumCollisionObjects(); ++i) {
    btCollisionObject* o = world.getCollisionObjectArray()[i];
    if (o->getBroadphaseHandle()->m_collisionFilterGroup == kBirdGroup)
      return *btRigidBody::upcast(o);
  }
  ADD_FAILURE() << "no bird in the world";
  std::abort();
}

// The mean colour of the pixels where `painted` differs from `plain` (the bird's pixels) in
// the middle of the image, away from the corner label and the legend at the right edge.
Colour birdColour(const Image& painted, const Image& plain, int& pixels) {
  double sum[3] = {0, 0, 0};
  pixels = 0;
  for (int y = painted.height / 5; y < painted.height * 4 / 5; ++y) {
    for (int x = painted.width / 5; x < painted.width * 3 / 5; ++x) {
      const std::uint8_t *p = painted.at(x, y), *q = plain.at(x, y);
      if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) continue;
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
      ++pixels;
    }
  }
  const double n = std::max(1, pixels) * 255.0;
  return Colour(float(sum[0] / n), float(sum[1] / n), float(sum[2] / n));
}

TEST(SceneRenderer, BankColourPaintsTheRightWingDownRedTheLeftBlueAndLevelGrey) {
  testing::TestWorld w;
  Scene scene = parseScene(kOneBird, "inline.toml");
  auto inst = addSceneToWorld(w.world, scene);
  btRigidBody& body = birdBody(w.world);
  OffscreenContext gl(int(scene.render.width), int(scene.render.height));

  // The bird rolled by roll_deg about its forward axis (+x), drawn in `colour` with the bank
  // ramp's ends at +-bank_max_deg; `bank_deg` is its bank as bankAngleOf measures it.
  const auto renderAtRoll = [&](double roll_deg, RenderColour colour, double bank_max_deg,
                                double& bank_deg) {
    const Quat q(Eigen::AngleAxisd(radians(roll_deg), Vec3::UnitX()));
    bank_deg = degrees(bankAngleOf(BodyFrame::of(q)));
    btTransform t = body.getWorldTransform();
    t.setRotation(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())));
    body.setWorldTransform(t);
    RenderSettings settings = scene.render;
    settings.colour = colour;
    settings.bank_max = bank_max_deg;
    SceneRenderer painter(w.world, *inst, settings);
    return painter.render(0.0);
  };
  // The bird's mean colour at a roll, against the same bird drawn plain.
  const auto birdAtRoll = [&](double roll_deg, double bank_max_deg, double& bank_deg) {
    int pixels = 0;
    const Colour c =
        birdColour(renderAtRoll(roll_deg, RenderColour::kBank, bank_max_deg, bank_deg),
                   renderAtRoll(roll_deg, RenderColour::kPlain, bank_max_deg, bank_deg), pixels);
    EXPECT_GT(pixels, 20) << roll_deg << " deg";
    return c;
  };

  // Rolling +30 deg about +x puts the right wing (the side axis, +z) down: a positive bank.
  double right = 0, left = 0, level = 0, right_wide = 0;
  const Colour red = birdAtRoll(30.0, 45.0, right);
  EXPECT_NEAR(right, 30.0, 1e-6);
  // Red, not the acceleration ramp's orange: green and blue alike (lit and edge-blended).
  EXPECT_GT(red.x(), 1.5f * red.z()) << red.transpose();
  EXPECT_NEAR(red.y(), red.z(), 0.25f * red.x()) << red.transpose();
  const Colour blue = birdAtRoll(-30.0, 45.0, left);
  EXPECT_NEAR(left, -30.0, 1e-6);
  EXPECT_GT(blue.z(), 1.5f * blue.x()) << blue.transpose();
  // Level is a neutral grey (the acceleration ramp's middle is green).
  const Colour grey = birdAtRoll(0.0, 45.0, level);
  EXPECT_NEAR(level, 0.0, 1e-9);
  EXPECT_NEAR(grey.x(), grey.z(), 0.1f * grey.z()) << grey.transpose();
  EXPECT_NEAR(grey.y(), grey.x(), 0.15f * grey.x()) << grey.transpose();
  // The same bank on a ramp twice as wide is nearer the grey.
  const Colour pale = birdAtRoll(30.0, 90.0, right_wide);
  EXPECT_LT(pale.x() - pale.z(), 0.8f * (red.x() - red.z()))
      << pale.transpose() << " against " << red.transpose();

  // The legend at the right edge: red at its top, grey in its middle, blue at its bottom.
  const Image image = renderAtRoll(0.0, RenderColour::kBank, 45.0, level);
  const int bar_h = image.height / 3, x = image.width - 30 - 3, top = image.height / 3;
  const std::uint8_t *hi = image.at(x, top + 1), *mid = image.at(x, top + bar_h / 2),
                     *lo = image.at(x, top + bar_h - 2);
  EXPECT_GT(hi[0], 2 * hi[2]);
  EXPECT_NEAR(int(mid[0]), int(mid[1]), 8);
  EXPECT_NEAR(int(mid[0]), int(mid[2]), 8);
  EXPECT_GT(int(mid[0]), 180);
  EXPECT_GT(lo[2], 2 * lo[0]);
}

TEST(SceneRenderer, TheDivergingRampRunsBlueGreyRedAndClamps) {
  const Colour blue = divergingColour(0.0), grey = divergingColour(0.5), red = divergingColour(1.0);
  EXPECT_GT(blue.z(), 4 * blue.x());
  EXPECT_GT(red.x(), 4 * red.z());
  EXPECT_FLOAT_EQ(grey.x(), grey.z());
  EXPECT_EQ(divergingColour(-3.0), blue);
  EXPECT_EQ(divergingColour(7.0), red);
  // Halfway between an end and the middle, halfway in colour.
  EXPECT_TRUE(divergingColour(0.25).isApprox(0.5f * (blue + grey)));
}

}  // namespace
}  // namespace flock2
