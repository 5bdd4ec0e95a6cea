#pragma once
// What the run tests read of a run's folder: a file's bytes, a fresh scratch folder, summary.csv
// without its wall-clock column.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace flock2::test {

/// The bytes of file `p` ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh, empty folder path per process and name: ctest runs a file's tests in parallel
/// processes.
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("flock2-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  return p;
}

/// CSV text without its last column (summary.csv's wall_s, the one value that depends on the
/// wall clock).
inline std::string withoutLastColumn(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace flock2::test
