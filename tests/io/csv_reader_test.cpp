#include "flock2/io/csv_reader.hpp"
#include "flock2/io/csv_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace flock2 {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() /
                     ("flock2-csv-" + std::to_string(::getpid()) + "-" + name + ".csv");
  std::ofstream(p) << text;
  return p;
}

std::string errorOf(const fs::path& p) {
  try {
    CsvReader csv(p);
    std::vector<double> row;
    while (csv.next(row)) {
    }
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(CsvReader, ReadsRowsByColumnName) {
  const fs::path p = write("good", "time_s,x_m\n0,1.5\n0.1,nan\n\n0.2,-3e2\r\n");
  CsvReader csv(p);
  EXPECT_EQ(csv.column("x_m"), 1);
  EXPECT_EQ(csv.column("y_m"), -1);
  std::vector<double> row;
  ASSERT_TRUE(csv.next(row));
  EXPECT_EQ(row[1], 1.5);
  ASSERT_TRUE(csv.next(row));
  EXPECT_TRUE(std::isnan(row[1]));
  ASSERT_TRUE(csv.next(row));
  EXPECT_EQ(row[1], -300.0);
  EXPECT_FALSE(csv.next(row));
  fs::remove(p);
}

TEST(CsvReader, NotMeasuredIsWrittenNAAndReadBackAsNaN) {
  const fs::path p = write("na", "");
  {
    CsvWriter out(p, {"a", "b", "c"});
    out.row({1.0, std::nan(""), 2.5});
  }
  std::ifstream in(p);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(line, "1,NA,2.5");
  CsvReader csv(p);
  std::vector<double> row;
  ASSERT_TRUE(csv.next(row));
  EXPECT_EQ(row[0], 1.0);
  EXPECT_TRUE(std::isnan(row[1]));
  EXPECT_EQ(row[2], 2.5);
  fs::remove(p);
  // "NA" is a whole field; "NAB" is not a number.
  EXPECT_NE(errorOf(write("nab", "a,b\n1,NAB\n")).find("not a number"), std::string::npos);
}

TEST(CsvReader, BadRowsAreNamedWithFileAndLine) {
  const fs::path more = write("more", "a,b\n1,2\n1,2,3\n");
  EXPECT_NE(errorOf(more).find(":3: field 2 (b): too many fields"), std::string::npos)
      << errorOf(more);
  const fs::path fewer = write("fewer", "a,b,c\n1,2\n");
  EXPECT_NE(errorOf(fewer).find(":2: field 2 (b): too few fields"), std::string::npos)
      << errorOf(fewer);
  const fs::path word = write("word", "a,b\n1,x\n");
  EXPECT_NE(errorOf(word).find(":2: field 2 (b): not a number"), std::string::npos)
      << errorOf(word);
  EXPECT_NE(errorOf("/nonexistent/file.csv").find("cannot open"), std::string::npos);
  CsvReader csv(more);
  EXPECT_THROW(csv.require("z"), std::runtime_error);
  for (const fs::path& p : {more, fewer, word}) fs::remove(p);
}

}  // namespace
}  // namespace flock2
