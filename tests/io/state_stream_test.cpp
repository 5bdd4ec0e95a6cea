// The checkpoint byte stream: values and lists come back as written, empty lists included, and
// a stream cut short or out of order is refused.
#include "flock2/io/state_stream.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace flock2 {
namespace {

struct Pair {
  float a;
  std::int32_t b;
};

TEST(StateStream, ValuesAndListsComeBackAsWrittenEmptyListsIncluded) {
  StateWriter out;
  out.section("TEST");
  out.put(2.5);
  out.putVector(std::vector<Pair>{{1.5f, 7}, {-2.0f, 9}});
  out.putVector(std::vector<Pair>{});  // an empty list: data() may be null on either side
  out.putValues(std::vector<double>{});
  out.putString("");
  const auto& bytes = out.bytes();
  StateReader in(bytes.data(), bytes.size(), "test.bin");
  in.section("TEST");
  EXPECT_EQ(in.get<double>(), 2.5);
  std::vector<Pair> pairs, none{{3.0f, 1}};
  in.getVector(pairs);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].a, -2.0f);
  EXPECT_EQ(pairs[1].b, 9);
  in.getVector(none);
  EXPECT_TRUE(none.empty());
  std::vector<double> empty;
  in.getValues(empty);
  EXPECT_EQ(in.getString(), "");
  EXPECT_EQ(in.remaining(), 0u);
}

TEST(StateStream, AShortOrMisorderedStreamIsRefused) {
  StateWriter out;
  out.section("TEST");
  out.putVector(std::vector<double>{1.0, 2.0});
  const auto& bytes = out.bytes();
  StateReader cut(bytes.data(), bytes.size() - 1, "cut.bin");
  cut.section("TEST");
  std::vector<double> v;
  EXPECT_THROW(cut.getVector(v), CheckpointError);
  StateReader other(bytes.data(), bytes.size(), "other.bin");
  EXPECT_THROW(other.section("NOPE"), CheckpointError);
}

}  // namespace
}  // namespace flock2
