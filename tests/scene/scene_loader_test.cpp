// Every kind of bad scene fails before anything runs, naming file:line:column, the key and what
// was expected.
#include "flock2/scene/scene_loader.hpp"
#include "flock2/version.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace flock2 {
namespace {

const char* kMinimal = R"(
[simulation]
duration = 2.0
settle_time = 0.5

[[flock]]
count = 10
)";

// The single message of a scene that must fail.
std::string failure(const std::string& text, std::vector<std::string> sets = {}) {
  try {
    parseScene(text, "test.toml", sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the scene loaded";
  return "";
}

TEST(SceneLoader, DefaultsAreTheAppendixAValuesButTheFlightLaw) {
  const Scene s = parseScene(kMinimal, "test.toml");
  EXPECT_EQ(s.birdCount(), 10);
  EXPECT_DOUBLE_EQ(s.simulation.dt, 0.005);
  EXPECT_DOUBLE_EQ(s.social.avoid, 0.02);
  EXPECT_DOUBLE_EQ(s.social.align, 0.60);
  EXPECT_DOUBLE_EQ(s.social.cohesion, 0.004);
  EXPECT_DOUBLE_EQ(s.social.boundary, 0.10);
  EXPECT_DOUBLE_EQ(s.social.boundary_size, 20);
  EXPECT_EQ(s.neighbours, 7);
  EXPECT_DOUBLE_EQ(s.field_of_view_deg, 290);
  EXPECT_DOUBLE_EQ(s.flight.thrust, 0.2373);
  // The two flight defaults that differ from Appendix A (README, "Constants that differ"):
  // k_r 70 ms instead of 250 ms, and the speed hold (tau 1 s) on.
  EXPECT_DOUBLE_EQ(s.flight.reaction_time, 0.07);
  EXPECT_DOUBLE_EQ(s.flight.cruise_hold_time, 1.0);
  EXPECT_DOUBLE_EQ(appendixAFlightParams().reaction_time, 0.25);
  EXPECT_NEAR(s.neighbourParams().field_of_view, 290 * M_PI / 180, 1e-15);
}

TEST(SceneLoader, MissingFileAndFolder) {
  try {
    loadScene("/no/such/scene.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/no/such/scene.toml: cannot open the scene file (no such file)");
  }
  try {
    loadScene(std::filesystem::temp_directory_path());
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder; expected a scene file"), std::string::npos);
  }
}

TEST(SceneLoader, TomlSyntaxErrorHasItsPosition) {
  const std::string m = failure("[simulation]\ndt = = 3\n");
  EXPECT_EQ(m.rfind("test.toml:2:", 0), 0u) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST(SceneLoader, UnknownKeySuggestsTheNearestAndPaperSymbols) {
  std::string m = failure(std::string(kMinimal) + "[social]\nboundry = 0.2\n");
  EXPECT_EQ(m, "test.toml:9:1: [social] boundry: unknown key; did you mean \"boundary\"?");
  m = failure(std::string(kMinimal) + "[social]\nk_bound = 0.2\n");
  EXPECT_EQ(m, "test.toml:9:1: [social] k_bound: unknown key; did you mean \"boundary\"?");
  m = failure(std::string(kMinimal) + "[socail]\n");
  EXPECT_EQ(m, "test.toml:8:2: unknown table or key \"socail\"; did you mean \"social\"?");
}

TEST(SceneLoader, WrongTypeNamesWhatWasExpected) {
  const std::string m = failure(std::string(kMinimal) + "[social]\nfov = \"wide\"\n");
  EXPECT_EQ(m,
            "test.toml:9:7: [social] fov: expected a number in [0.0, 360.0] degrees, got a "
            "string 'wide'");
  const std::string v = failure(std::string(kMinimal) + "[world]\nwind = [1, 2]\n");
  EXPECT_NE(v.find("[world] wind: expected an array of 3 numbers m/s, got an array"),
            std::string::npos)
      << v;
}

TEST(SceneLoader, OutOfRangeShowsTheRange) {
  const std::string m = failure(std::string(kMinimal) + "[social]\nneighbors = 40\n");
  EXPECT_EQ(m, "test.toml:9:13: [social] neighbors: expected an integer in [0, 16] birds, got 40");
  const std::string dt = failure("[simulation]\ndt = -1\n[[flock]]\n");
  EXPECT_EQ(dt, "test.toml:2:6: [simulation] dt: expected a number in (0.0, 0.1] s, got -1");
}

TEST(SceneLoader, ImpossibleCombinations) {
  EXPECT_NE(failure("[simulation]\nduration = 1\nsettle_time = 2\n[[flock]]\n")
                .find("[simulation] settle_time: must be shorter than duration"),
            std::string::npos);
  EXPECT_NE(failure(std::string(kMinimal) + "[world]\nmin = [0, 0, 0]\nmax = [15, 100, 100]\n")
                .find("a wrapped world must be at least 2 R + 1 m wide"),
            std::string::npos);
  EXPECT_NE(
      failure("[simulation]\nduration = 2\nsettle_time = 1\n[[flock]]\ncenter = [0, 5, 0]\n")
          .find("test.toml:5:10: [flock 0] center: the spawn region (y -25.0 to 35.0 m) must lie "
                "between the ground (0.0 m) and the ceiling (150.0 m)"),
      std::string::npos);
  EXPECT_NE(failure("[simulation]\nduration = 2\nsettle_time = 1\n")
                .find("a scene needs at least one [[flock]]"),
            std::string::npos);
  EXPECT_NE(failure("[simulation]\nduration = 2\nsettle_time = 1\n[flock]\ncount = 3\n")
                .find("flock must be written [[flock]]"),
            std::string::npos);
  EXPECT_NE(failure(std::string(kMinimal) + "[flight]\nmin_speed = 20\n")
                .find("[flight] min_speed: must be below max_speed (18.0 m/s)"),
            std::string::npos);
}

TEST(SceneLoader, ModelsAndSteering) {
  EXPECT_EQ(parseScene(kMinimal, "t.toml", std::vector<std::string>{"simulation.model=reynolds"})
                .simulation.model,
            SceneModel::kReynolds);
  EXPECT_EQ(
      parseScene(kMinimal, "t.toml", std::vector<std::string>{"simulation.steering=kinematic"})
          .simulation.steering,
      SceneSteering::kKinematic);
  EXPECT_NE(failure(kMinimal, {"simulation.model=reynolds", "simulation.steering=kinematic"})
                .find("applies to model = \"flock2\" only"),
            std::string::npos);
  EXPECT_EQ(failure(kMinimal, {"simulation.model=boids"}),
            "--set simulation.model: [simulation] model: expected one of \"flock2\", "
            "\"reynolds\", got \"boids\"");
  const Scene r = parseScene(kMinimal, "t.toml", std::vector<std::string>{"reynolds.avoid=0.2"});
  EXPECT_EQ(r.reynolds.avoid, 0.2);
  EXPECT_EQ(r.reynolds.align, 0.60);     // R_align, Appendix A
  EXPECT_EQ(r.reynolds.cohesion, 0.08);  // R_cohes, Appendix A
}

TEST(SceneLoader, PerceptionReadings) {
  // The default reading (docs/murmuration/readings.md): integrating targets, the boundary term
  // toward the flock centroid, avoidance at any distance.
  const SocialParams d = parseScene(kMinimal, "t.toml").socialParams();
  EXPECT_EQ(d.targets, TargetReading::kIntegrating);
  EXPECT_EQ(d.boundary_centroid, BoundaryCentroid::kFlock);
  EXPECT_EQ(d.avoid_radius, 0.0);
  EXPECT_EQ(d.boundary_weight, BoundaryWeight::kCount);
  EXPECT_EQ(d.centrality_floor, 0.0);
  EXPECT_EQ(d.bearing_frame, BearingFrame::kBody);
  const Scene m = parseScene(
      kMinimal, "t.toml",
      std::vector<std::string>{"social.bearing_frame=motion", "flight.cruise_hold_time=1"});
  EXPECT_EQ(m.socialParams().bearing_frame, BearingFrame::kMotion);
  EXPECT_EQ(m.flightParams().cruise_hold_time, 1.0);
  EXPECT_EQ(parseScene(resolvedSceneToml(m), "r.toml").flightParams().cruise_hold_time, 1.0);
  const SocialParams c = parseScene(kMinimal, "t.toml",
                                    std::vector<std::string>{"social.boundary_weight=centrality",
                                                             "social.centrality_floor=0.35",
                                                             "social.boundary_centroid=neighbours"})
                             .socialParams();
  EXPECT_EQ(c.boundary_weight, BoundaryWeight::kCentrality);
  EXPECT_EQ(c.centrality_floor, 0.35);
  // The trim's time constant belongs to the trimmed frame alone, and survives a round trip.
  const Scene tr =
      parseScene(kMinimal, "t.toml",
                 std::vector<std::string>{"social.bearing_frame=trimmed", "social.trim_time=0.5"});
  EXPECT_EQ(tr.socialParams().bearing_frame, BearingFrame::kTrimmed);
  EXPECT_EQ(parseScene(resolvedSceneToml(tr), "r.toml").socialParams().trim_time, 0.5);
  EXPECT_NE(failure(kMinimal, {"social.trim_time=0.5"})
                .find("[social] trim_time: does not apply to bearing_frame = \"body\" (only to "
                      "bearing_frame = \"trimmed\")"),
            std::string::npos);
  EXPECT_EQ(c.boundary_centroid, BoundaryCentroid::kNeighbours);
  EXPECT_NE(
      failure(kMinimal, {"social.centrality_floor=1"}).find("expected a number in [0.0, 1.0)"),
      std::string::npos);
  const SocialParams v =
      parseScene(kMinimal, "t.toml",
                 std::vector<std::string>{"social.targets=literal", "social.avoid_radius=2",
                                          "social.boundary_centroid=visible"})
          .socialParams();
  EXPECT_EQ(v.targets, TargetReading::kLiteral);
  EXPECT_EQ(v.boundary_centroid, BoundaryCentroid::kVisible);
  EXPECT_EQ(v.avoid_radius, 2.0);
  EXPECT_EQ(failure(kMinimal, {"social.boundary_centroid=local"}),
            "--set social.boundary_centroid: [social] boundary_centroid: expected one of "
            "\"flock\", \"visible\", \"neighbours\", got \"local\"");
  EXPECT_NE(failure(kMinimal, {"social.avoid_radius=-1"}).find("avoid_radius"), std::string::npos);
}

TEST(SceneLoader, TheTurnCommitRefusesTheWrappedTargetSumAndTheLevelLead) {
  // The commit's unwrapped bearings need the saturating sum; the pair is refused at the key that
  // turned the sum off, naming both keys and the fix.
  EXPECT_EQ(failure(std::string(kMinimal) +
                    "[social]\nalign_turn_commit = true\nsaturating_target = false\n"),
            "test.toml:10:21: [social] saturating_target: must be true with align_turn_commit = "
            "true (test.toml:9:21), whose unwrapped bearings the wrapped sum would undo; remove "
            "saturating_target = false or set align_turn_commit = false");
  EXPECT_NE(failure(kMinimal, {"social.align_turn_commit=true", "social.saturating_target=false"})
                .find("--set social.saturating_target: [social] saturating_target: must be true"),
            std::string::npos);
  EXPECT_TRUE(
      parseScene(kMinimal, "t.toml", std::vector<std::string>{"social.align_turn_commit=true"})
          .socialParams()
          .integrator.saturating_sum);
  EXPECT_NE(failure(kMinimal, {"social.align_turn_commit=true", "social.level_lead=true"})
                .find("--set social.level_lead: [social] level_lead: cannot be combined with "
                      "align_turn_commit = true"),
            std::string::npos);
  EXPECT_TRUE(parseScene(kMinimal, "t.toml", std::vector<std::string>{"social.level_lead=true"})
                  .socialParams()
                  .level_lead);
  // The level lead without a lead would do nothing; a heading leak always saturates the sum, so
  // the commit with saturating_target = false is fine there.
  EXPECT_NE(failure(kMinimal, {"social.level_lead=true", "social.align_lead_time=0"})
                .find("[social] level_lead: needs align_lead_time > 0"),
            std::string::npos);
  EXPECT_FALSE(parseScene(kMinimal, "t.toml",
                          std::vector<std::string>{"social.align_turn_commit=true",
                                                   "social.saturating_target=false",
                                                   "social.heading_decay_time=1"})
                   .socialParams()
                   .integrator.saturating_sum);
}

TEST(SceneLoader, EveryProblemIsReportedAtOnce) {
  try {
    parseScene(std::string(kMinimal) + "[social]\nfov = 400\nalign = -1\nfoo = 1\n", "t.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.messages().size(), 3u);
  }
}

TEST(SceneLoader, OverridesApplyAndAreCheckedLikeTheFile) {
  const std::vector<std::string> sets = {"social.boundary=0", "flock.0.count=25",
                                         "world.wind=[1,0,0]", "simulation.model=flock2"};
  const Scene s = parseScene(kMinimal, "test.toml", sets);
  EXPECT_EQ(s.social.boundary, 0.0);
  EXPECT_EQ(s.flocks[0].count, 25);
  EXPECT_EQ(s.world.wind.x(), 1.0);
  EXPECT_EQ(failure(kMinimal, {"social.boundry=0"}),
            "--set social.boundry: [social] boundry: unknown key; did you mean \"boundary\"?");
  EXPECT_EQ(
      failure(kMinimal, {"social.fov=abc"}),
      "--set social.fov: [social] fov: expected a number in [0.0, 360.0] degrees, got a string "
      "'abc'");
  EXPECT_NE(failure(kMinimal, {"flock.3.count=1"}).find("is not an index of the 1 entries"),
            std::string::npos);
  EXPECT_NE(failure(kMinimal, {"nonsense"}).find("expected key.path=value"), std::string::npos);
}

TEST(SceneLoader, ResolvedSceneReadsBackIdentically) {
  Scene s = parseScene(kMinimal, "test.toml",
                       std::vector<std::string>{"social.fov=291.3", "flight.thrust=0.1"});
  const std::string text = resolvedSceneToml(s);
  const Scene back = parseScene(text, "resolved.toml");
  const std::string again = resolvedSceneToml(back);
  EXPECT_EQ(again.substr(again.find("[simulation]")), text.substr(text.find("[simulation]")));
  EXPECT_EQ(back.field_of_view_deg, 291.3);
  EXPECT_EQ(back.flight.thrust, 0.1);
  // The header names the commit and every --set, so a folder tells how it was made.
  EXPECT_NE(text.find(std::string("(commit ") + commitId() + ")"), std::string::npos);
  EXPECT_NE(text.find("#   --set social.fov=291.3\n#   --set flight.thrust=0.1\n"),
            std::string::npos);
}

TEST(SceneLoader, AShortRunFromTheCommandLineMovesTheSettleTimeAndSaysSo) {
  const std::string scene = "[simulation]\nduration = 20\nsettle_time = 5\n[[flock]]\n";
  // --set simulation.duration=2 below the file's settle time: half the run, with a warning.
  const Scene s = parseScene(scene, "test.toml", std::vector<std::string>{"simulation.duration=2"});
  EXPECT_EQ(s.simulation.settle_time, 1.0);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0],
            "--set simulation.duration=2.0: shorter than the scene's settle_time (5.0 s, "
            "test.toml:3:15); settle_time 1.0 s (half the run) is used; --set "
            "simulation.settle_time=... to choose");
  // Both given by --set, or both in the file: an error naming the fix.
  EXPECT_EQ(failure(scene, {"simulation.duration=2", "simulation.settle_time=3"}),
            "--set simulation.settle_time: [simulation] settle_time: must be shorter than "
            "duration (2.0 s, --set simulation.duration); lower settle_time or raise duration "
            "(e.g. --set simulation.settle_time=1.0)");
  EXPECT_NE(failure("[simulation]\nduration = 1\nsettle_time = 2\n[[flock]]\n")
                .find("test.toml:3:15: [simulation] settle_time: must be shorter than duration "
                      "(1.0 s, test.toml:2:12)"),
            std::string::npos);
  // A run that needs no change has no warning.
  EXPECT_TRUE(parseScene(scene, "test.toml", std::vector<std::string>{"simulation.duration=6"})
                  .warnings.empty());
}

TEST(SceneLoader, AnAngleThatLooksLikeRadiansIsAcceptedWithAWarning) {
  const Scene s = parseScene(std::string(kMinimal) + "[social]\nfov = 5.06\n", "test.toml");
  EXPECT_EQ(s.field_of_view_deg, 5.06);  // accepted as written: a narrow cone is legal
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0],
            "test.toml:9:7: [social] fov: 5.06 degrees is less than 2 pi; angles are in degrees "
            "here (the default is 290.0); if you meant 5.06 rad, write 289.9");
  // Nor is a value that read as radians would be out of range (5 rad = 286.5 > 180).
  EXPECT_TRUE(
      parseScene(std::string(kMinimal) + "[render]\nbank_max = 5\n", "t.toml").warnings.empty());
  // Plausible degrees, and keys whose default is small, are not warned about.
  EXPECT_TRUE(
      parseScene(std::string(kMinimal) + "[social]\nfov = 120\n", "t.toml").warnings.empty());
  EXPECT_TRUE(parseScene(std::string(kMinimal).replace(std::string(kMinimal).find("count"), 0,
                                                       "heading = 3\n"),
                         "t.toml")
                  .warnings.empty());
  EXPECT_EQ(parseScene(kMinimal, "t.toml", std::vector<std::string>{"avoidance.ray_angle=0.4"})
                .warnings.size(),
            1u);
}

TEST(SceneLoader, TheProjectsScenesLoad) {
  for (const char* name : {"quick", "murmuration", "no-boundary", "collide", "energy-flock2",
                           "sweep-base", "energy-kinematic", "energy-reynolds", "waves-flock2",
                           "waves-reynolds", "obstacles", "predator", "user-mesh"}) {
    const auto path =
        std::filesystem::path(FLOCK2_SOURCE_DIR) / "scenes" / (std::string(name) + ".toml");
    EXPECT_NO_THROW(loadScene(path)) << name;
  }
}

TEST(SceneLoader, ObstaclesAndPredatorsReadBackIdentically) {
  const std::string text = std::string(kMinimal) + R"(
[[obstacle]]
shape = "cylinder"
radius = 2.5
height = 40.0
position = [10.0, 20.0, 0.0]
rotation = [0.0, 30.0, 0.0]

[[obstacle]]
shape = "mesh"
mesh = ")" + (std::filesystem::path(FLOCK2_SOURCE_DIR) / "meshes/tower.obj").string() +
                           R"("
scale = [2.0, 1.0, 2.0]

[[predator]]
position = [0.0, 100.0, 0.0]
heading = 45.0

[hunt]
target = "isolated"

[escape]
fov = 290.0
)";
  const Scene s = parseScene(text, "test.toml");
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].shape, ObstacleKind::kCylinder);
  EXPECT_EQ(s.obstacles[1].scale, Vec3(2.0, 1.0, 2.0));
  ASSERT_EQ(s.predators.size(), 1u);
  EXPECT_EQ(s.hunt.target, TargetRule::kIsolated);
  EXPECT_NEAR(s.escapeParams().field_of_view, 290.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(s.predator_flight.mass, 0.8);
  const std::string resolved = resolvedSceneToml(s);
  EXPECT_EQ(resolvedSceneToml(parseScene(resolved, "test.toml")), resolved);
}

TEST(SceneLoader, BadObstaclesAndPredatorsNameTheProblem) {
  const std::string base = std::string(kMinimal) + "\n[[obstacle]]\n";
  EXPECT_EQ(failure(base + "shape = \"mesh\"\n"),
            "test.toml:10:9: [obstacle 0] mesh: shape = \"mesh\" needs a mesh file "
            "(mesh = \"path/to/file.obj\")");
  EXPECT_EQ(
      failure(base + "shape = \"sphere\"\nsize = [1.0, 2.0, 3.0]\n"),
      "test.toml:11:8: [obstacle 0] size: does not apply to shape = \"sphere\" (only to shape = "
      "\"box\")");
  EXPECT_EQ(failure(base + "shape = \"capsule\"\nradius = 3.0\nheight = 4.0\n"),
            "test.toml:12:10: [obstacle 0] height: a capsule's height (caps included) must be at "
            "least 2 radius (6.0 m)");
  EXPECT_EQ(
      failure(base + "shape = \"cone\"\n"),
      "test.toml:10:9: [obstacle 0] shape: expected one of \"box\", \"sphere\", \"cylinder\", "
      "\"capsule\", \"mesh\", got \"cone\"");
  EXPECT_EQ(failure(std::string(kMinimal) + "\n[[predator]]\nposition = [0.0, -5.0, 0.0]\n"),
            "test.toml:10:12: [predator 0] position: must lie inside the world, above the ground");
  EXPECT_EQ(failure(std::string(kMinimal) + "\n[hunt]\ncatch_radius = 9.0\n[[predator]]\n"),
            "test.toml:10:16: [hunt] catch_radius: must be smaller than strike_distance (5.0 m)");
  EXPECT_EQ(
      failure(std::string(kMinimal) + "\n[[obstacle]]\n", {"simulation.model=reynolds"}),
      "--set simulation.model: [simulation] model: obstacles and predators steer by turn "
      "demands, which the Reynolds baseline does not use; use model = \"flock2\" or remove them");
}

TEST(SceneLoader, RenderSettingsAndAnUnknownBirdMeshPath) {
  const Scene s = parseScene(kMinimal, "test.toml", std::vector<std::string>{"render.look=dart"});
  EXPECT_EQ(s.render.look, RenderLook::kDart);
  EXPECT_EQ(s.render.bird_mesh.substr(s.render.bird_mesh.size() - 19), "meshes/starling.obj");
  EXPECT_EQ(failure(kMinimal, {"output.render=true", "render.bird_mesh=/no/such/bird.obj"}),
            "--set render.bird_mesh: [render] bird_mesh: /no/such/bird.obj: no such file");
  EXPECT_EQ(failure(kMinimal, {"render.width=0"}),
            "--set render.width: [render] width: expected an integer in [16, 16384] pixels, got 0");
  EXPECT_EQ(failure(kMinimal, {"render.bank_max=0"}),
            "--set render.bank_max: [render] bank_max: expected a number in (0.0, 180.0] degrees, "
            "got 0");
  EXPECT_EQ(failure(kMinimal, {"render.camera=\"drone\""}),
            "--set render.camera: [render] camera: expected one of \"fixed\", \"orbit\", "
            "\"follow\", got \"drone\"");
}

TEST(SceneLoader, AMissingOrBadMeshFileIsAnErrorAtItsKeyNamingTheFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "flock2-scene-mesh";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.toml";
  std::ofstream(dir / "empty.obj").flush();
  auto load = [&](const std::string& mesh, std::vector<std::string> sets = {}) {
    std::ofstream(scene) << kMinimal << "\n[[obstacle]]\nshape = \"mesh\"\nmesh = \"" << mesh
                         << "\"\n";
    try {
      loadScene(scene, sets);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  // Relative paths are taken from the scene file's folder.
  EXPECT_EQ(load("nothing.obj"), scene.string() + ":11:8: [obstacle 0] mesh: " +
                                     (dir / "nothing.obj").string() + ": no such file");
  EXPECT_EQ(load("empty.obj"), scene.string() + ":11:8: [obstacle 0] mesh: " +
                                   (dir / "empty.obj").string() + ": the file is empty");
  // --set paths are taken from the working folder.
  const std::string set = load("empty.obj", {"obstacle.0.mesh=/no/such/mesh.stl"});
  EXPECT_EQ(set, "--set obstacle.0.mesh: [obstacle 0] mesh: /no/such/mesh.stl: no such file");
}

}  // namespace
}  // namespace flock2
