// Whole runs: determinism across thread counts, reproduction from the resolved scene, and the
// sanity of a 500-bird flock.
#include "flock2/run/scene_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include "flock2/analysis/field_observables.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "run/run_files.hpp"

namespace flock2 {
namespace {

namespace fs = std::filesystem;

const char* kScene = R"(
[simulation]
duration = 6.0
settle_time = 1.0
seed = 42

[world]
min = [-60.0, 0.0, -60.0]
max = [60.0, 100.0, 60.0]

[output]
trajectory_every = 200

[[flock]]
count = 500
shape = "box"
center = [0.0, 40.0, 0.0]
size = [40.0, 20.0, 40.0]
heading_spread = 360.0
)";

using test::scratch;
using test::slurp;

std::vector<std::vector<double>> readCsv(const fs::path& p, std::vector<std::string>& header) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  return rows;
}

class SceneRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Scene scene = parseScene(kScene, "inline.toml");
    one_ = scratch("threads1");
    runScene(scene, {one_, 1, {}});
    for (const int threads : {2, 3, 7}) {  // 3 and 7 split 500 birds into uneven blocks
      others_.push_back(scratch("threads" + std::to_string(threads)));
      runScene(scene, {others_.back(), threads, {}});
    }
    two_ = others_[0];
  }
  static fs::path one_, two_;
  static std::vector<fs::path> others_;  // the runs on 2, 3 and 7 threads
};
fs::path SceneRunTest::one_, SceneRunTest::two_;
std::vector<fs::path> SceneRunTest::others_;

TEST_F(SceneRunTest, SameSceneAndSeedGiveBitIdenticalOutputsOnOneTwoThreeAndSevenThreads) {
  for (const fs::path& other : others_) {
    for (const char* file : {"series.csv", "final_state.csv", "trajectory.csv", "scene.toml"}) {
      const std::string a = slurp(one_ / file), b = slurp(other / file);
      EXPECT_FALSE(a.empty()) << file;
      EXPECT_EQ(a, b) << file << " of " << other;
    }
  }
}

// FNV-1a, 64 bits, of a file's bytes: a fingerprint that is the same on every machine.
std::uint64_t fingerprint(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The golden fingerprint of this suite's 500-bird, 6 s run (final_state.csv). A change that
// alters the model's results on purpose updates it here and says so in CHANGELOG.md; a change
// that was meant to leave results alone must not.
constexpr std::uint64_t kGoldenFinalState = 0x49d449a35c882052ull;

TEST_F(SceneRunTest, TheFinalStateMatchesTheGoldenFingerprint) {
  const std::uint64_t got = fingerprint(slurp(one_ / "final_state.csv"));
  EXPECT_EQ(got, kGoldenFinalState)
      << "final_state.csv fingerprint 0x" << std::hex << got
      << ": the results changed; if on purpose, set kGoldenFinalState and note it in CHANGELOG.md";
}

// summary.csv without its wall_s column (the only value that depends on the wall clock).
std::string summaryWithoutWallTime(const fs::path& dir) {
  return test::withoutLastColumn(slurp(dir / "summary.csv"));
}

TEST_F(SceneRunTest, ASceneRunSteppedInPiecesWritesTheSameFilesAsRunScene) {
  const fs::path dir = scratch("pieces");
  RunOptions options{dir, 2, {}};
  {
    SceneRun run(parseScene(kScene, "inline.toml"), options);
    ASSERT_EQ(run.plannedSteps(), 1200);
    EXPECT_EQ(run.step(1), 1);
    EXPECT_EQ(run.step(7), 7);
    EXPECT_THROW(run.step(run.plannedSteps()), std::out_of_range);  // past the recorded end
    EXPECT_EQ(run.step(run.plannedSteps() - run.stepsFlown()), 1200 - 8);
    EXPECT_DOUBLE_EQ(run.time(), 6.0);
    const RunResult& r = run.finish();
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(r.steps, 1200);
    EXPECT_THROW(run.step(1), std::logic_error);
  }
  for (const char* file : {"series.csv", "final_state.csv", "trajectory.csv", "scene.toml"})
    EXPECT_EQ(slurp(dir / file), slurp(one_ / file)) << file;
  EXPECT_EQ(summaryWithoutWallTime(dir), summaryWithoutWallTime(one_));
  fs::remove_all(dir);
}

TEST_F(SceneRunTest, ASceneRunThatRecordsNothingFliesTheSameStatesAndRows) {
  SceneRun run(loadScene(one_ / "scene.toml"), RunOptions{{}, 3, {}});
  EXPECT_FALSE(run.recording());
  run.step(1200);
  run.step(5);  // nothing recorded, so it may fly past the scene's duration
  EXPECT_EQ(run.stepsFlown(), 1205);
  const fs::path dir = scratch("recorded");
  SceneRun recorded(loadScene(one_ / "scene.toml"), RunOptions{dir, 1, {}});
  recorded.step(600);
  SceneRun bare(loadScene(one_ / "scene.toml"), RunOptions{{}, 1, {}});
  bare.step(600);
  const FlockSnapshot &a = recorded.state(), &b = bare.state();
  ASSERT_EQ(a.size(), 500u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << i;
    ASSERT_EQ(a.orientation[i].coeffs(), b.orientation[i].coeffs()) << i;
    ASSERT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << i;
  }
  // The on-demand row is the row series.csv holds for t = 3 s.
  const std::vector<double> row = bare.seriesRow();
  EXPECT_EQ(bare.seriesColumnNames(), seriesColumns());
  std::vector<std::string> header;
  const auto rows = readCsv(one_ / "series.csv", header);
  ASSERT_EQ(row.size(), rows[30].size());
  for (std::size_t c = 0; c < row.size(); ++c)
    EXPECT_NEAR(row[c], rows[30][c], 1e-9 * std::max(1.0, std::abs(row[c]))) << header[c];
  EXPECT_EQ(bare.observablesRow().size(), observableColumns().size());
  recorded.finish();
  EXPECT_TRUE(recorded.result().interrupted);  // 600 of 1200 steps: no summary.csv
  EXPECT_FALSE(fs::exists(dir / "summary.csv"));
  EXPECT_TRUE(fs::exists(dir / "final_state.csv"));
  fs::remove_all(dir);
}

TEST_F(SceneRunTest, TheResolvedSceneReproducesTheRun) {
  const fs::path again = scratch("again");
  runScene(loadScene(one_ / "scene.toml"), {again, 2, {}});
  EXPECT_EQ(slurp(again / "final_state.csv"), slurp(one_ / "final_state.csv"));
  EXPECT_EQ(slurp(again / "series.csv"), slurp(one_ / "series.csv"));
}

TEST(SceneRun, SummaryWritesNAForAnalysesThatDidNotRun) {
  const std::string text = R"(
[simulation]
duration = 0.2
settle_time = 0.1
[[flock]]
count = 20
)";
  auto summary = [](const fs::path& dir) {
    std::ifstream in(dir / "summary.csv");
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    std::map<std::string, std::string> fields;
    std::stringstream hs(header), rs(row);
    for (std::string h, v; std::getline(hs, h, ',') && std::getline(rs, v, ',');) fields[h] = v;
    return fields;
  };
  const fs::path plain = scratch("summary-plain"), energy = scratch("summary-energy");
  runScene(parseScene(text, "inline.toml"), {plain, 1, {}});
  auto f = summary(plain);
  for (const char* c :
       {"spectral_events", "event_energy", "low_band_energy", "high_band_energy", "P_mech_W",
        "P_turn_W", "induced_turn_W", "obstacle_collisions", "catches"}) {
    EXPECT_EQ(f[c], "NA") << c;
  }
  EXPECT_EQ(f["birds"], "20");
  EXPECT_NE(f["polarization"], "NA");
  // Asked for, the powers are measured numbers.
  runScene(parseScene(text, "inline.toml", std::vector<std::string>{"output.energy=true"}),
           {energy, 1, {}});
  f = summary(energy);
  EXPECT_GT(std::stod(f["P_mech_W"]), 0.0);
  EXPECT_EQ(f["spectral_events"], "NA");
  fs::remove_all(plain);
  fs::remove_all(energy);
}

TEST(SceneRun, ResultsDoNotDependOnTheBroadphaseMargin) {
  const Scene scene =
      parseScene(kScene, "inline.toml",
                 std::vector<std::string>{"simulation.duration=2.0", "flock.0.count=200"});
  const fs::path a = scratch("margin-a"), b = scratch("margin-b");
  RunOptions options{a, 2, {}};
  options.dbvt_margin = 0.05;  // Bullet's default
  runScene(scene, options);
  options.out_dir = b;
  options.dbvt_margin = 0.5;
  runScene(scene, options);
  EXPECT_EQ(slurp(a / "final_state.csv"), slurp(b / "final_state.csv"));
  EXPECT_EQ(slurp(a / "series.csv"), slurp(b / "series.csv"));
}

TEST_F(SceneRunTest, FiveHundredBirdsStayFiniteAboveGroundAndApart) {
  std::vector<std::string> header;
  const auto series = readCsv(one_ / "series.csv", header);
  ASSERT_EQ(header, seriesColumns());
  ASSERT_EQ(series.size(), 61u);  // every 0.1 s from 0 to 6 s
  const auto col = [&](const char* name) {
    return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  double worst_close = 0;
  for (const auto& row : series) {
    for (double v : row) ASSERT_TRUE(std::isfinite(v));
    EXPECT_GE(row[col("min_height_m")], 0.0);
    worst_close = std::max(worst_close, row[col("close_fraction")]);
  }
  std::printf(
      "[measured] 500 birds, 6 s: worst close (< 0.2 m) fraction %.4f, final speed %.2f "
      "m/s, polarization %.3f\n",
      worst_close, series.back()[col("mean_speed_mps")], series.back()[col("polarization")]);
  EXPECT_LT(worst_close, 0.01);
  std::vector<std::string> fh;
  const auto final_state = readCsv(one_ / "final_state.csv", fh);
  ASSERT_EQ(final_state.size(), 500u);
  for (const auto& row : final_state) {
    for (double v : row) ASSERT_TRUE(std::isfinite(v));
    EXPECT_GE(row[2], 0.0);  // y_m: nobody under the ground
  }
}

// Obstacles and predators: the same outputs on one and two threads, and the world columns.
TEST(SceneRun, ObstaclesAndPredatorsAreBitIdenticalOnOneAndTwoThreads) {
  const std::string text = std::string(kScene) + R"(
[[obstacle]]
shape = "box"
size = [6.0, 80.0, 6.0]
position = [20.0, 40.0, 0.0]

[[obstacle]]
shape = "mesh"
mesh = ")" + (fs::path(FLOCK2_SOURCE_DIR) / "meshes/tower.obj").string() +
                           R"("
scale = [1.5, 2.5, 1.5]
position = [-30.0, 0.0, 10.0]

[[predator]]
position = [0.0, 90.0, -40.0]

[hunt]
cruise_time = 0.5
)";
  const Scene scene =
      parseScene(text, "inline.toml",
                 std::vector<std::string>{"simulation.duration=3.0", "simulation.settle_time=0.5",
                                          "flock.0.count=300"});
  const fs::path a = scratch("world-1"), b = scratch("world-2");
  runScene(scene, {a, 1, {}});
  runScene(scene, {b, 2, {}});
  for (const char* file : {"series.csv", "final_state.csv", "predators.csv", "catches.csv"}) {
    const std::string x = slurp(a / file);
    EXPECT_FALSE(x.empty()) << file;
    EXPECT_EQ(x, slurp(b / file)) << file;
  }
  std::vector<std::string> header;
  const auto rows = readCsv(a / "series.csv", header);
  std::vector<std::string> expected = seriesColumns();
  const auto world = worldSeriesColumns(scene);
  expected.insert(expected.end(), world.begin(), world.end());
  EXPECT_EQ(header, expected);
  ASSERT_FALSE(rows.empty());
  const auto col = [&](const char* name) {
    return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (const auto& r : rows) {  // every world column is a finite, plausible number
    EXPECT_GE(r[col("closest_obstacle_m")], 0.0);
    EXPECT_LE(r[col("closest_obstacle_m")], scene.avoidance.look_ahead);
    EXPECT_GE(r[col("reacting_fraction")], 0.0);
    EXPECT_LE(r[col("reacting_fraction")], 1.0);
    EXPECT_TRUE(std::isfinite(r[col("predator_distance_m")]));
  }
}

}  // namespace
}  // namespace flock2

namespace flock2 {
namespace {

// Two flocks: the collision columns of series.csv.
std::vector<double> lastCollisionRow(const std::string& second_center, double second_heading,
                                     std::vector<std::string>& header) {
  const std::string text = R"(
[simulation]
duration = 1.0
settle_time = 0.5
[world]
min = [-100.0, 0.0, -100.0]
max = [100.0, 150.0, 100.0]
[social]
boundary = 0.0
[output]
final_state = false
[[flock]]
count = 60
shape = "ball"
radius = 4.0
center = [0.0, 60.0, 0.0]
[[flock]]
count = 60
shape = "ball"
radius = 4.0
center = )" + second_center +
                           R"(
heading = )" + std::to_string(second_heading) +
                           "\n";
  const fs::path dir = scratch("collision");
  runScene(parseScene(text, "two-flocks.toml"), {dir, 1, {}});
  const auto rows = readCsv(dir / "series.csv", header);
  fs::remove_all(dir);
  return rows.back();
}

double column(const std::vector<double>& row, const std::vector<std::string>& header,
              const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return it == header.end() ? NAN : row[std::size_t(it - header.begin())];
}

TEST(SceneRunCollision, FlocksApartDoNotMixAndFlocksTogetherDo) {
  std::vector<std::string> h1, h2;
  // 60 m apart along z, flying the same way: no bird sees the other flock.
  const std::vector<double> apart = lastCollisionRow("[0.0, 60.0, 60.0]", 0.0, h1);
  EXPECT_EQ(column(apart, h1, "mixing_fraction"), 0.0);
  EXPECT_EQ(column(apart, h1, "overlap_m"), 0.0);
  EXPECT_LT(column(apart, h1, "heading_change_1_deg"), 30.0);
  // Spawned in the same ball: about half of every bird's neighbours are from the other flock.
  const std::vector<double> together = lastCollisionRow("[0.0, 60.0, 0.0]", 0.0, h2);
  EXPECT_GT(column(together, h2, "mixing_fraction"), 0.3);
  EXPECT_GT(column(together, h2, "overlap_m"), 2.0);
}

// The largest mixing fraction over a head-on collision of two balls of 300 birds (the density of
// scenes/collide.toml, 60 m apart, 10 m/s toward each other, dt 3 ms, boundary term off), with
// `model_line` set in [simulation].
double peakHeadOnMixing(const std::string& model_line) {
  std::string text = R"(
[simulation]
dt = 0.003
duration = 6.0
settle_time = 0.5
seed = 1
)" + model_line + R"(
[world]
min = [-100.0, 0.0, -150.0]
max = [100.0, 150.0, 150.0]
wrap = true
[social]
boundary = 0.0
[output]
final_state = false
series_interval = 0.1
)";
  for (const char* side :
       {"[0.0, 80.0, -30.0]\nheading = 90.0", "[0.0, 80.0, 30.0]\nheading = -90.0"}) {
    text += std::string("[[flock]]\ncount = 300\nshape = \"ball\"\nradius = 19.6\nspeed = 10.0\n") +
            "center = " + side + "\n";
  }
  const fs::path dir = scratch("head-on");
  runScene(parseScene(text, "head-on.toml"), {dir, 1, {}});
  std::vector<std::string> header;
  const auto rows = readCsv(dir / "series.csv", header);
  fs::remove_all(dir);
  double peak = 0;
  for (const auto& r : rows) peak = std::max(peak, column(r, header, "mixing_fraction"));
  return peak;
}

// Section 3.4 at 2 x 300 birds: the default mixes less than the Reynolds baseline, and under a
// bound that Appendix A's flight law (k_r 250 ms, constant thrust) does not meet. Measured: the
// default 0.110 (seed 1; 0.092-0.160 over seeds 1-4 of docs/murmuration/head-on-600.toml;
// stop 32's explicit servo 0.119), Reynolds 0.42 (0.41-0.43), the old flight law 0.343
// (0.31-0.36). The paper's target (below 0.05) is met at the scene's size, 2 x 5,000 birds
// (README "Collision"), not at this one.
TEST(SceneRunCollision, HeadOnTheDefaultMixesLessThanReynolds) {
  const double flock2 = peakHeadOnMixing("");
  const double reynolds = peakHeadOnMixing("model = \"reynolds\"");
  std::printf("[measured] head-on, 2 x 300 birds: peak mixing Flock2 %.3f, Reynolds %.3f\n", flock2,
              reynolds);
  EXPECT_GT(reynolds, 0.2);  // they meet
  EXPECT_LT(flock2, reynolds - 0.03);
  EXPECT_LT(flock2, 0.25);
}

// The demo scene (scenes/quick.toml: 1,000 birds, random headings) flown 30 s with the defaults,
// k_r 70 ms (the author's program's turn time constant) with the speed hold
// (docs/murmuration/readings.md, "The speed hold with k_r 70 ms") and the implicit servo at
// 100 rad/s (stop 33). Measured, largest cluster over 20-30 s: 0.862 / 0.846 / 0.914 (seeds
// 1-3), at 30 s 0.634 (seed 1; ten seeds: 81.1 % over 20-30 s, seed 5 under 0.6 at 30 s);
// stop 32's explicit servo 0.849 / 0.954 / 0.957, 0.981; Appendix A's flight law (k_r 0.25 s,
// constant thrust; the default before stop 23) 0.43 / 0.63 / 0.56.
TEST(SceneRunMurmuration, TheDemoGathersIntoOneFlock) {
  const std::vector<std::string> set = {"simulation.duration=30.0", "output.final_state=false"};
  const Scene scene = loadScene(fs::path(FLOCK2_SOURCE_DIR) / "scenes/quick.toml", set);
  ASSERT_EQ(scene.flocks.at(0).count, 1000);
  const fs::path dir = scratch("quick-gathers");
  runScene(scene, {dir, 1, {}});  // one thread: no OpenMP spinning beside other tests
  std::vector<std::string> header;
  const auto rows = readCsv(dir / "series.csv", header);
  fs::remove_all(dir);
  ASSERT_FALSE(rows.empty());
  double sum = 0;
  int n = 0;
  for (const auto& r : rows) {
    if (column(r, header, "time_s") < 20.0) continue;
    sum += column(r, header, "largest_cluster_fraction");
    ++n;
  }
  ASSERT_GT(n, 0);
  const double last = column(rows.back(), header, "largest_cluster_fraction");
  std::printf(
      "[measured] quick.toml: largest cluster %.3f at 30 s, "
      "%.3f over 20-30 s\n",
      last, sum / n);
  EXPECT_NEAR(column(rows.back(), header, "time_s"), 30.0, 1e-6);
  EXPECT_GE(last, 0.6);
  EXPECT_GE(sum / n, 0.6);
}

}  // namespace
}  // namespace flock2

namespace flock2 {
namespace {

// A run that diverges (an attitude servo with almost no damping) stops with NonFiniteError, and
// every streamed output ends at a whole row. (runScene flushes every output before it throws;
// the writers' destructors would flush them during the unwinding too, so this checks the
// behaviour a user sees, not which of the two did it.)
TEST(SceneRun, ANonFiniteStopLeavesEveryOutputAtAWholeRow) {
  const std::string text = R"(
[simulation]
duration = 5.0
settle_time = 0.5
[flight]
reaction_time = 0.25     # s, Appendix A: the blow-up below is timed for its 48 rad/s servo
attitude_bandwidth = 12.0
attitude_servo = "explicit"
attitude_damping = 0.02
[output]
trajectory_every = 20
observables = true
observables_interval = 0.25
spectrum = true
spectrum_window = 32
[[flock]]
count = 200
radius = 15.0
center = [0.0, 60.0, 0.0]
[[predator]]
position = [0.0, 100.0, -40.0]
)";
  const fs::path out = scratch("non-finite");
  EXPECT_THROW(runScene(parseScene(text, "inline.toml"), {out, 2, {}}), NonFiniteError);
  for (const char* file : {"series.csv", "trajectory.csv", "observables.csv", "predators.csv",
                           "catches.csv", "spectrum.csv", "spectrogram.csv"}) {
    const std::string s = slurp(out / file);
    ASSERT_FALSE(s.empty()) << file;
    EXPECT_EQ(s.back(), '\n') << file << " ends inside a row";
    std::istringstream in(s);
    std::string header, line;
    std::getline(in, header);
    const auto fields = std::count(header.begin(), header.end(), ',');
    long rows = 0;
    while (std::getline(in, line)) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields) << file << ": " << line;
      ++rows;
    }
    if (std::string(file) != "catches.csv") EXPECT_GT(rows, 1) << file;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace flock2
