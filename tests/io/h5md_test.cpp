// H5MD trajectories: the writer's layout read back exactly, the same values as the CSV trajectory
// of the same run, equal files for equal runs, and a killed writer's file read up to its last
// whole frame.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "flock2/io/csv_reader.hpp"
#include "flock2/io/h5md_reader.hpp"
#include "flock2/io/h5md_writer.hpp"
#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene_loader.hpp"

namespace flock2 {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("flock2-h5md-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A made-up state of `n` birds that differs from frame to frame.
FlockSnapshot madeUp(std::size_t n, int frame) {
  FlockSnapshot s;
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = double(i) + 0.1 * frame;
    s.position[i] = Vec3(std::sin(a) * 50, 40 + a / 3, std::cos(a) * 1e-3);
    s.velocity[i] = Vec3(10 + a, -a / 7, 1.0 / (a + 1));
    s.orientation[i] = Quat(Eigen::AngleAxisd(a, Vec3(1, 2, 3).normalized()));
    s.angular_velocity[i] = Vec3(a * 1e-7, -a, 3.25);
  }
  return s;
}

H5mdInfo info(std::size_t n) {
  H5mdInfo i;
  i.creator_version = "test";
  i.box.edges = Vec3(200, 150, 120);
  i.box.periodic = {true, false, true};
  i.species.assign(n, 0);
  i.parameters = "[simulation]\ndt = 0.005\n";
  return i;
}

TEST(H5md, WhatIsWrittenReadsBackExactly) {
  const fs::path dir = scratch("roundtrip");
  const std::size_t n = 37;
  {
    H5mdWriter w(dir / "t.h5", n, info(n));
    for (int f = 0; f < 3; ++f) w.frame(10 * f, 0.05 * f, madeUp(n, f));
    EXPECT_EQ(w.frames(), 3u);
    EXPECT_TRUE(fs::exists(dir / "t.h5.partial"));
  }  // the destructor closes and renames
  ASSERT_TRUE(fs::exists(dir / "t.h5"));
  EXPECT_FALSE(fs::exists(dir / "t.h5.partial"));
  const H5mdReader r(dir / "t.h5");
  ASSERT_EQ(r.frames(), 3u);
  EXPECT_EQ(r.birds(), n);
  EXPECT_TRUE(r.hasAttitude());
  EXPECT_EQ(r.steps(), (std::vector<long>{0, 10, 20}));
  EXPECT_EQ(r.times(), (std::vector<double>{0.0, 0.05, 0.1}));
  EXPECT_EQ(r.box().edges, Vec3(200, 150, 120));
  EXPECT_TRUE(r.box().periodic[0]);
  EXPECT_FALSE(r.box().periodic[1]);
  EXPECT_TRUE(r.box().periodic[2]);
  EXPECT_EQ(r.parameters(), "[simulation]\ndt = 0.005\n");
  FlockSnapshot got;
  for (int f = 0; f < 3; ++f) {
    r.read(std::size_t(f), got);
    const FlockSnapshot want = madeUp(n, f);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(got.position[i], want.position[i]);
      ASSERT_EQ(got.velocity[i], want.velocity[i]);
      ASSERT_EQ(got.orientation[i].coeffs(), want.orientation[i].coeffs());
      ASSERT_EQ(got.angular_velocity[i], want.angular_velocity[i]);
    }
  }
  EXPECT_THROW(r.read(3, got), std::out_of_range);
  fs::remove_all(dir);
}

TEST(H5md, TheLayoutHasTheH5mdGroupsAttributesAndUnits) {
  const fs::path dir = scratch("layout");
  {
    H5mdWriter w(dir / "t.h5", 4, info(4));
    w.frame(0, 0.0, madeUp(4, 0));
  }
  const hid_t f = H5Fopen((dir / "t.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* path :
       {"h5md", "h5md/author", "h5md/creator", "h5md/modules/units", "particles/birds/box",
        "particles/birds/box/edges", "particles/birds/species", "particles/birds/position/step",
        "particles/birds/position/time", "particles/birds/position/value",
        "particles/birds/velocity/step", "particles/birds/velocity/value",
        "particles/birds/orientation/value", "particles/birds/angular_velocity/value",
        "parameters/scene"}) {
    EXPECT_GT(H5Oexists_by_name(f, path, H5P_DEFAULT), 0) << path;
  }
  EXPECT_GT(H5Aexists_by_name(f, "h5md", "version", H5P_DEFAULT), 0);
  EXPECT_GT(H5Aexists_by_name(f, "h5md/author", "name", H5P_DEFAULT), 0);
  EXPECT_GT(H5Aexists_by_name(f, "particles/birds/box", "boundary", H5P_DEFAULT), 0);
  EXPECT_GT(H5Aexists_by_name(f, "particles/birds/box", "dimension", H5P_DEFAULT), 0);
  for (const char* path :
       {"particles/birds/position/value", "particles/birds/position/time",
        "particles/birds/velocity/value", "particles/birds/angular_velocity/value"}) {
    EXPECT_GT(H5Aexists_by_name(f, path, "unit", H5P_DEFAULT), 0) << path;
  }
  // velocity's step is position's (a hard link: the same object).
  H5O_info_t a, b;
  ASSERT_GE(H5Oget_info_by_name(f, "particles/birds/position/step", &a, H5P_DEFAULT), 0);
  ASSERT_GE(H5Oget_info_by_name(f, "particles/birds/velocity/step", &b, H5P_DEFAULT), 0);
  EXPECT_EQ(a.addr, b.addr);
  // One chunk per frame, shuffled and deflated.
  const hid_t d = H5Dopen2(f, "particles/birds/position/value", H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(d);
  hsize_t chunk[3] = {};
  EXPECT_EQ(H5Pget_chunk(dcpl, 3, chunk), 3);
  EXPECT_EQ(chunk[0], 1u);
  EXPECT_EQ(chunk[1], 4u);
  EXPECT_EQ(chunk[2], 3u);
  EXPECT_EQ(H5Pget_nfilters(dcpl), 2);
  H5Pclose(dcpl);
  H5Dclose(d);
  H5Fclose(f);
  fs::remove_all(dir);
}

const char* kScene = R"(
[simulation]
duration = 1.0
settle_time = 0.5
seed = 7
[output]
trajectory_every = 20
[[flock]]
count = 120
radius = 12.0
[[flock]]
count = 30
radius = 5.0
center = [40.0, 60.0, 0.0]
)";

// CsvWriter's text of a number.
std::string csvText(double v) {
  char buf[32];
  if (v == std::floor(v) && std::abs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

TEST(H5md, ARunsH5mdTrajectoryHoldsTheValuesOfItsCsvTrajectory) {
  const fs::path csv = scratch("run-csv"), h5 = scratch("run-h5"), h5b = scratch("run-h5-2");
  runScene(parseScene(kScene, "t.toml"), {csv, 1, {}});
  const Scene scene =
      parseScene(kScene, "t.toml", std::vector<std::string>{"output.trajectory_format=\"h5md\""});
  runScene(scene, {h5, 2, {}});
  runScene(scene, {h5b, 1, {}});
  ASSERT_FALSE(fs::exists(h5 / "trajectory.csv"));
  // Equal runs (any thread count) write equal files: no time stamps in them.
  EXPECT_EQ(slurp(h5 / "trajectory.h5"), slurp(h5b / "trajectory.h5"));
  const H5mdReader r(h5 / "trajectory.h5");
  ASSERT_EQ(r.frames(), 11u);  // steps 0, 20, ..., 200
  ASSERT_EQ(r.birds(), 150u);
  EXPECT_EQ(r.parameters(), slurp(h5 / "scene.toml"));
  CsvReader in(csv / "trajectory.csv");
  std::ifstream text(csv / "trajectory.csv");
  std::string line;
  std::getline(text, line);  // header
  FlockSnapshot s;
  long rows = 0;
  for (std::size_t k = 0; k < r.frames(); ++k) {
    r.read(k, s);
    for (std::size_t i = 0; i < s.size(); ++i, ++rows) {
      ASSERT_TRUE(std::getline(text, line));
      const Vec3 &p = s.position[i], &v = s.velocity[i], &w = s.angular_velocity[i];
      const Quat& q = s.orientation[i];
      std::string want;
      for (double x : {double(r.steps()[k]), r.times()[k], double(i), p.x(), p.y(), p.z(), v.x(),
                       v.y(), v.z(), q.w(), q.x(), q.y(), q.z(), w.x(), w.y(), w.z()})
        want += (want.empty() ? "" : ",") + csvText(x);
      ASSERT_EQ(line, want) << "frame " << k << " bird " << i;
    }
  }
  EXPECT_FALSE(std::getline(text, line));
  EXPECT_EQ(rows, 11 * 150);
  for (const fs::path& d : {csv, h5, h5b}) fs::remove_all(d);
}

TEST(H5md, AKilledWriterLeavesAFileOfWholeFrames) {
  const fs::path dir = scratch("killed");
  const std::size_t n = 500;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // writes 5 frames and dies without closing anything
    H5mdWriter* w = new H5mdWriter(dir / "t.h5", n, info(n));
    for (int f = 0; f < 5; ++f) w->frame(f, 0.005 * f, madeUp(n, f));
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_FALSE(fs::exists(dir / "t.h5"));
  const H5mdReader r(dir / "t.h5.partial");
  ASSERT_EQ(r.frames(), 5u);
  FlockSnapshot got;
  r.read(4, got);
  EXPECT_EQ(got.position[n - 1], madeUp(n, 4).position[n - 1]);
  fs::remove_all(dir);
}

TEST(H5md, ReadingWhatIsNotATrajectoryNamesTheFile) {
  const fs::path dir = scratch("bad");
  std::ofstream(dir / "x.h5") << "not hdf5\n";
  try {
    H5mdReader r(dir / "x.h5");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.h5: not an HDF5 file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(H5mdReader(dir / "missing.h5"), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flock2
