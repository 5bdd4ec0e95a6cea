// The off-screen renderer: birds land where the camera projection says, a blank scene is sky and
// ground only, renders repeat exactly, bad sizes are errors.
#include "flock2/render/renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "flock2/render/offscreen_context.hpp"

namespace flock2 {
namespace {

constexpr int kWidth = 320, kHeight = 240;

// One context and renderer for the whole suite (creating them is the slow part).
struct Gl {
  ~Gl() { context.makeCurrent(); }  // the renderer's GL objects go with this context
  OffscreenContext context{kWidth, kHeight};
  Renderer renderer{kWidth, kHeight};
  int starling = renderer.upload(
      loadTriangleMesh(std::filesystem::path(FLOCK2_SOURCE_DIR) / "meshes/starling.obj"));
};
Gl& gl() {
  static Gl instance;
  instance.context.makeCurrent();  // another suite's context may have been current
  return instance;
}

RenderFrame blankFrame() {
  RenderFrame f;
  f.camera.position = Vec3(0, 50, -60);
  f.camera.target = Vec3(0, 45, 0);
  f.camera.fov = 50;
  return f;
}

bool reddish(const std::uint8_t* p) {
  return p[0] > 90 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
}

TEST(Renderer, ABlankSceneIsSkyAboveAndGroundBelow) {
  const Image image = gl().renderer.render(blankFrame());
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  const std::uint8_t* top = image.at(kWidth / 2, 0);
  const std::uint8_t* bottom = image.at(kWidth / 2, kHeight - 1);
  EXPECT_GT(top[2], top[0]);        // sky: blue over red
  EXPECT_GT(bottom[1], bottom[2]);  // ground: green over blue
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.at(x, y);
      ASSERT_GT(int(p[0]) + p[1] + p[2], 3 * 60) << "a dark pixel at " << x << ", " << y;
      ASSERT_FALSE(reddish(p)) << x << ", " << y;
    }
  }
}

TEST(Renderer, BirdsAppearWhereTheCameraProjectionPutsThem) {
  RenderFrame f = blankFrame();
  const std::vector<Vec3> positions = {{-10, 50, 0}, {12, 54, 4}, {0, 42, -10}};
  const std::vector<Quat> orientations(3, Quat::Identity());
  const std::vector<Colour> colours = {Colour(0.8f, 0.05f, 0.05f)};
  for (BirdLook look : {BirdLook::kMesh, BirdLook::kDart}) {
    f.groups = {{gl().starling, look, 12.0f, positions, orientations, colours}};
    // Seen from above-behind so the darts, flat in the wing plane, show their area.
    f.camera.position = Vec3(0, 90, -40);
    const Image image = gl().renderer.render(f);
    for (const Vec3& p : positions) {
      const auto px = f.camera.project(p, kWidth, kHeight);
      ASSERT_TRUE(px);
      EXPECT_TRUE(reddish(image.at(int(px->x()), int(px->y()))))
          << "no bird at pixel " << px->transpose() << " for " << p.transpose();
    }
    // Far from every bird the image is not red.
    EXPECT_FALSE(reddish(image.at(5, 5)));
    EXPECT_FALSE(reddish(image.at(kWidth / 2, kHeight - 5)));
  }
}

TEST(Renderer, TheSameFrameRendersTheSameImageTwice) {
  RenderFrame f = blankFrame();
  const std::vector<Vec3> positions = {{-10, 50, 0}, {5, 45, 3}};
  const std::vector<Quat> orientations = {Quat::Identity(),
                                          Quat(Eigen::AngleAxisd(0.7, Vec3::UnitX()))};
  const std::vector<Colour> colours = {Colour(0.1f, 0.1f, 0.1f), Colour(0.9f, 0.5f, 0.1f)};
  f.groups = {{gl().starling, BirdLook::kMesh, 10.0f, positions, orientations, colours}};
  const Image a = gl().renderer.render(f), b = gl().renderer.render(f);
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Renderer, ImpossibleSizesAreErrors) {
  gl();  // a current context
  EXPECT_THROW(Renderer(0, 100), RenderError);
  EXPECT_THROW(Renderer(100, 20000), RenderError);
  EXPECT_THROW(OffscreenContext(-5, 10), RenderError);
  try {
    OffscreenContext(20000, 10);
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "impossible image size 20000x10 (each side must be 1 to 16384 pixels)");
  }
  gl().context.makeCurrent();
}

TEST(Renderer, PngFilesRoundTrip) {
  const Image a = gl().renderer.render(blankFrame());
  const auto path = std::filesystem::temp_directory_path() / "flock2-render-test.png";
  writePng(path, a);
  EXPECT_EQ(readPng(path).rgb, a.rgb);
  EXPECT_THROW(writePng("/no/such/folder/x.png", a), RenderError);
}

}  // namespace
}  // namespace flock2
