// Every input the fuzzers found (and the seeds kept beside them) replays cleanly:
// tests/fuzz/regressions/scene/* through the scene checks, regressions/mesh/* through the mesh
// checks. A check that fails aborts, which fails this test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz/fuzz_checks.hpp"

namespace flock2 {
namespace {

namespace fs = std::filesystem;

int replay(const char* folder, void (*check)(const std::uint8_t*, std::size_t)) {
  int count = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(FLOCK2_SOURCE_DIR) / "tests/fuzz/regressions" / folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++count;
  }
  return count;
}

TEST(FuzzRegressions, SceneInputsReplayCleanly) {
  EXPECT_GE(replay("scene", &fuzz::checkSceneInput), 1);
}

TEST(FuzzRegressions, MeshInputsReplayCleanly) {
  EXPECT_GE(replay("mesh", &fuzz::checkMeshInput), 3);
}

}  // namespace
}  // namespace flock2
