// The scene renderer's colour modes: "bank" paints a bird by its signed bank angle.
#include "flock2/render/scene_renderer.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

  const auto renderAtBank = [&](double roll_deg, RenderColour colour, double& bank_deg) {
    // Roll about the forward axis (+x) by roll_deg; bankAngleOf names the sign.
    const Quat q(Eigen::AngleAxisd(roll_deg * std::numbers::pi / 180.0, Vec3::UnitX()));
    bank_deg = bankAngleOf(BodyFrame::of(q)) * 180.0 / std::numbers::pi;
    btTransform t = body.getWorldTransform();
    t.setRotation(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())));
    body.setWorldTransform(t);
    RenderSettings settings = scene.render;
    settings.colour = colour;
    SceneRenderer painter(w.world, *inst, settings);
    return painter.render(0.0);
  };

  double right = 0, left = 0, level = 0;
  // Rolling one way banks the right wing down (positive); the other way the left.
  const double roll =
      bankAngleOf(BodyFrame::of(Quat(Eigen::AngleAxisd(0.5, Vec3::UnitX())))) > 0 ? 30.0 : -30.0;
  int pixels = 0;
  const Colour red = birdColour(renderAtBank(roll, RenderColour::kBank, right),
                                renderAtBank(roll, RenderColour::kPlain, right), pixels);
  EXPECT_NEAR(right, 30.0, 1e-6);
  EXPECT_GT(pixels, 20);
  EXPECT_GT(red.x(), 1.5f * red.z()) << red.transpose();  // lit and edge-blended
  const Colour blue = birdColour(renderAtBank(-roll, RenderColour::kBank, left),
                                 renderAtBank(-roll, RenderColour::kPlain, left), pixels);
  EXPECT_NEAR(left, -30.0, 1e-6);
  EXPECT_GT(pixels, 20);
  EXPECT_GT(blue.z(), 1.5f * blue.x()) << blue.transpose();
  const Colour grey = birdColour(renderAtBank(0.0, RenderColour::kBank, level),
                                 renderAtBank(0.0, RenderColour::kPlain, level), pixels);
  EXPECT_NEAR(level, 0.0, 1e-9);
  EXPECT_GT(pixels, 20);
  EXPECT_NEAR(grey.x(), grey.z(), 0.1f * grey.z()) << grey.transpose();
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
