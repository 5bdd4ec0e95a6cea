// Checkpoint and restart: a 10 s run, and the same run stopped at 5 s with a checkpoint and
// resumed to 10 s, write the same files byte for byte (series, final state, trajectory,
// spectrum, predators and catches, energy, observables), with obstacles the birds touch, a
// predator that catches, the frequency analysis and the vision delay on, on 1 and 2 threads;
// writing checkpoints changes nothing; a damaged, foreign or other-version checkpoint is
// refused with a message that says which.
#include "flock2/run/checkpoint.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flock2/io/h5md_reader.hpp"
#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "run/run_files.hpp"

namespace flock2 {
namespace {

namespace fs = std::filesystem;

using test::scratch;
using test::slurp;

Scene testScene(const std::vector<std::string>& sets = {}) {
  return loadScene(fs::path(FLOCK2_SOURCE_DIR) / "tests/run/checkpoint.toml", sets);
}

// Every file of run `a` against the same file of run `b`, byte for byte (summary.csv without
// its wall time), but `skip`; `b` may hold checkpoints besides. Returns how many files were
// compared.
int expectSameFiles(const fs::path& a, const fs::path& b, const std::string& skip = "") {
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("checkpoint", 0) == 0 || name == skip) continue;
    const std::string x = slurp(entry.path()), y = slurp(b / name);
    if (name == "summary.csv") {
      EXPECT_EQ(test::withoutLastColumn(x), test::withoutLastColumn(y)) << name;
    } else {
      EXPECT_FALSE(x.empty()) << name;
      EXPECT_TRUE(x == y) << name << " of " << b << " differs from " << a;
    }
    ++compared;
  }
  for (const auto& entry : fs::directory_iterator(b)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name.rfind("checkpoint", 0) == 0 || fs::exists(a / name)) << "extra " << name;
  }
  return compared;
}

class CheckpointTest : public ::testing::Test {
 protected:
  // The plain run on `threads` (1 or 2), flown once per test process, when first asked for.
  static const fs::path& plain(int threads) {
    fs::path& dir = plain_[threads - 1];
    if (dir.empty()) {
      dir = scratch("plain" + std::to_string(threads));
      plain_result_[threads - 1] = runScene(testScene(), {dir, threads, {}});
    }
    return dir;
  }
  // The scene flown to 5 s on `threads` (runScene stops there with a checkpoint, as for an
  // interrupt), then resumed to the end on `resume_threads`.
  static RunResult stopAndResume(const fs::path& dir, int threads, int resume_threads,
                                 const std::vector<std::string>& sets = {}) {
    RunOptions first{dir, threads, {}};
    first.pause_after = 1000;
    const RunResult stopped = runScene(testScene(sets), first);
    EXPECT_TRUE(stopped.interrupted);
    EXPECT_EQ(stopped.steps, 1000);
    EXPECT_EQ(stopped.checkpoints, 1);
    EXPECT_TRUE(fs::exists(dir / kCheckpointFile));
    RunOptions second{dir, resume_threads, {}};
    second.resume = true;
    const RunResult resumed = runScene(testScene(sets), second);
    EXPECT_FALSE(resumed.interrupted);
    EXPECT_EQ(resumed.resumed_at, 1000);
    EXPECT_EQ(resumed.steps, 2000);
    return resumed;
  }
  // stopAndResume() into a fresh folder, whose files must be the plain run's on `threads`.
  static void expectResumedLikePlain(const std::string& name, int threads, int resume_threads) {
    const fs::path dir = scratch(name);
    stopAndResume(dir, threads, resume_threads);
    EXPECT_GE(expectSameFiles(plain(threads), dir), 12);
  }
  static fs::path plain_[2];
  static RunResult plain_result_[2];
};
fs::path CheckpointTest::plain_[2];
RunResult CheckpointTest::plain_result_[2];

TEST_F(CheckpointTest, TheSceneExercisesContactsCatchesAndTheSpectrum) {
  plain(1);
  const RunResult& r = plain_result_[0];
  EXPECT_GT(r.obstacle_collisions, 50);  // birds really touch the box, the sphere, the tower
  EXPECT_GT(r.ground_collisions, 50);
  EXPECT_GE(r.catches, 1);
  EXPECT_GT(r.low_band_energy, 0);
  EXPECT_EQ(r.checkpoints, 0);
  EXPECT_GE(expectSameFiles(plain(1), plain(2)), 12);  // and do not depend on threads
}

TEST_F(CheckpointTest, AResumedRunWritesTheSameFilesByteForByteOnOneThread) {
  expectResumedLikePlain("resumed1", 1, 1);
}

TEST_F(CheckpointTest, AResumedRunWritesTheSameFilesByteForByteOnTwoThreads) {
  expectResumedLikePlain("resumed2", 2, 2);
}

TEST_F(CheckpointTest, ACheckpointOfOneThreadResumesOnTwo) {
  expectResumedLikePlain("resumed12", 1, 2);
}

TEST_F(CheckpointTest, AResumedHdf5TrajectoryHoldsTheSameFrames) {
  const std::vector<std::string> h5md = {"output.trajectory_format=\"h5md\""};
  const fs::path plain_h5 = scratch("plain-h5md"), dir = scratch("resumed-h5md");
  runScene(testScene(h5md), {plain_h5, 1, {}});
  stopAndResume(dir, 1, 1, h5md);
  EXPECT_GE(expectSameFiles(plain_h5, dir, "trajectory.h5"), 12);  // the CSVs byte for byte
  const H5mdReader a(plain_h5 / "trajectory.h5"), b(dir / "trajectory.h5");
  // Measured here: even the HDF5 file's bytes are the same.
  EXPECT_TRUE(slurp(plain_h5 / "trajectory.h5") == slurp(dir / "trajectory.h5"));
  ASSERT_EQ(a.frames(), 21u);
  ASSERT_EQ(b.frames(), a.frames());
  EXPECT_EQ(b.steps(), a.steps());
  EXPECT_EQ(b.times(), a.times());
  FlockSnapshot x, y;
  for (std::size_t k = 0; k < a.frames(); ++k) {
    a.read(k, x), b.read(k, y);
    EXPECT_TRUE(x.position == y.position && x.velocity == y.velocity &&
                x.angular_velocity == y.angular_velocity)
        << "frame " << k;
    for (std::size_t i = 0; i < x.size(); ++i)
      ASSERT_TRUE(x.orientation[i].coeffs() == y.orientation[i].coeffs()) << "frame " << k;
  }
}

TEST_F(CheckpointTest, AResumeFromAnOlderCheckpointCutsTheFilesBack) {
  // As after a crash at 7.5 s with the last checkpoint at 5 s: the files hold rows and frames
  // past the checkpoint, which the resumed run cuts off before it writes them again.
  for (const bool h5md : {false, true}) {
    std::vector<std::string> sets = {"output.checkpoint_every=5"};
    if (h5md) sets.push_back("output.trajectory_format=\"h5md\"");
    const fs::path dir = scratch(h5md ? "older-h5md" : "older"), plain_run = scratch("older-plain");
    RunOptions first{dir, 1, {}};
    first.pause_after = 1500;
    runScene(testScene(sets), first);
    fs::rename(dir / kPreviousCheckpointFile, dir / kCheckpointFile);  // back to 5 s
    RunOptions second{dir, 1, {}};
    second.resume = true;
    EXPECT_EQ(runScene(testScene(sets), second).resumed_at, 1000);
    runScene(testScene(sets), {plain_run, 1, {}});
    EXPECT_GE(expectSameFiles(plain_run, dir, h5md ? "trajectory.h5" : ""), 12) << h5md;
    if (h5md) {
      const H5mdReader a(plain_run / "trajectory.h5"), b(dir / "trajectory.h5");
      EXPECT_EQ(b.steps(), a.steps());
    }
  }
}

TEST_F(CheckpointTest, WritingCheckpointsChangesNoResult) {
  const fs::path dir = scratch("every");
  const RunResult r = runScene(testScene({"output.checkpoint_every=2.5"}), {dir, 1, {}});
  EXPECT_EQ(r.checkpoints, 3);  // at 2.5, 5 and 7.5 s; none at the end
  EXPECT_TRUE(fs::exists(dir / kCheckpointFile));
  EXPECT_TRUE(fs::exists(dir / kPreviousCheckpointFile));
  EXPECT_GE(expectSameFiles(plain(1), dir, "scene.toml"), 12);  // it names checkpoint_every
}

TEST_F(CheckpointTest, TheComparisonSeesADifferentRun) {
  const fs::path dir = scratch("seed");
  runScene(testScene({"simulation.seed=8"}), {dir, 1, {}});
  EXPECT_NE(slurp(plain(1) / "series.csv"), slurp(dir / "series.csv"));
  EXPECT_NE(slurp(plain(1) / "final_state.csv"), slurp(dir / "final_state.csv"));
}

// A copy of a stopped run's folder, to damage.
fs::path stoppedRun(const std::string& name) {
  static const fs::path stopped = [] {
    const fs::path d = scratch("stopped");
    RunOptions o{d, 1, {}};
    o.pause_after = 200;
    runScene(testScene({"simulation.duration=2", "simulation.settle_time=1"}), o);
    return d;
  }();
  const fs::path copy = scratch(name);
  fs::copy(stopped, copy, fs::copy_options::recursive);
  return copy;
}

std::string refusal(const fs::path& dir, const std::vector<std::string>& sets = {
                                             "simulation.duration=2", "simulation.settle_time=1"}) {
  RunOptions o{dir, 1, {}};
  o.resume = true;
  try {
    SceneRun run(testScene(sets), o);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "(resumed)";
}

void patch(const fs::path& file, std::size_t at, unsigned char value) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(std::streamoff(at));
  f.put(char(value));
}

TEST(CheckpointFile, AStoppedRunResumes) {
  EXPECT_EQ(refusal(stoppedRun("good")), "(resumed)");
}

TEST(CheckpointFile, ACorruptCheckpointIsRefused) {
  const fs::path dir = stoppedRun("corrupt");
  const auto size = fs::file_size(dir / kCheckpointFile);
  patch(dir / kCheckpointFile, std::size_t(size - 100), 0x5a);
  const std::string why = refusal(dir);
  EXPECT_NE(why.find("corrupt checkpoint: the checksum"), std::string::npos) << why;
}

TEST(CheckpointFile, ATruncatedCheckpointIsRefused) {
  const fs::path dir = stoppedRun("truncated");
  fs::resize_file(dir / kCheckpointFile, fs::file_size(dir / kCheckpointFile) - 1);
  const std::string why = refusal(dir);
  EXPECT_NE(why.find("truncated checkpoint"), std::string::npos) << why;
}

TEST(CheckpointFile, AnotherFormatVersionIsRefused) {
  const fs::path dir = stoppedRun("version");
  patch(dir / kCheckpointFile, 8, 0x63);  // the format version follows the 8-byte magic
  const std::string why = refusal(dir);
  EXPECT_NE(why.find("checkpoint format version 99, but this flock2 reads version 3"),
            std::string::npos)
      << why;
}

TEST(CheckpointFile, AnotherScenesCheckpointIsRefused) {
  const std::string why =
      refusal(stoppedRun("scene"),
              {"simulation.duration=2", "simulation.settle_time=1", "simulation.seed=8"});
  EXPECT_NE(why.find("belongs to another scene (scene hash"), std::string::npos) << why;
}

TEST(CheckpointFile, NotACheckpointIsRefused) {
  const fs::path dir = stoppedRun("garbage");
  std::ofstream(dir / kCheckpointFile) << "not a checkpoint";
  const std::string why = refusal(dir);
  EXPECT_NE(why.find("not a flock2 checkpoint"), std::string::npos) << why;
}

TEST(CheckpointFile, NoCheckpointIsRefused) {
  const fs::path dir = stoppedRun("none");
  fs::remove(dir / kCheckpointFile);
  const std::string why = refusal(dir);
  EXPECT_NE(why.find("no checkpoint to resume from"), std::string::npos) << why;
}

TEST(CheckpointFile, ADamagedLatestCheckpointGivesWayToThePreviousOne) {
  const fs::path dir = scratch("fallback");
  RunOptions o{dir, 1, {}};
  o.pause_after = 300;
  const std::vector<std::string> sets = {"simulation.duration=2", "simulation.settle_time=1",
                                         "output.checkpoint_every=0.5"};
  EXPECT_EQ(runScene(testScene(sets), o).checkpoints, 3);  // at 100, 200 and (stopped) 300
  fs::resize_file(dir / kCheckpointFile, 100);
  const LoadedCheckpoint c = readCheckpoint(dir, sceneHash(testScene(sets)));
  EXPECT_EQ(c.header.step, 200);  // the previous one
  EXPECT_NE(c.note.find("truncated"), std::string::npos) << c.note;
}

TEST(CheckpointFile, AStreamedFileCutShortAfterTheCheckpointIsRefused) {
  const fs::path dir = stoppedRun("short-series");
  fs::resize_file(dir / "series.csv", 10);
  const std::string why = refusal(dir);
  EXPECT_NE(why.find("series.csv has 10 bytes where the checkpoint expects"), std::string::npos)
      << why;
}

}  // namespace
}  // namespace flock2
