// "Did you mean": edit distances and the nearest-candidate rule of cli/suggest.hpp.
#include "cli/suggest.hpp"

#include <gtest/gtest.h>

namespace swarm::cli {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndAdjacentSwaps) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("run", "run"), 0u);
  EXPECT_EQ(EditDistance("", "run"), 3u);
  EXPECT_EQ(EditDistance("rn", "run"), 1u);                 // insertion
  EXPECT_EQ(EditDistance("runn", "run"), 1u);               // deletion
  EXPECT_EQ(EditDistance("ran", "run"), 1u);                // substitution
  EXPECT_EQ(EditDistance("--episdoes", "--episodes"), 1u);  // swap of two neighbours
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("eval", "validate"), EditDistance("validate", "eval"));
}

TEST(Closest, SuggestsOnlyANearEnoughCandidate) {
  const std::vector<std::string> commands = {"run", "eval", "validate", "report",
                                             "config-reference"};
  EXPECT_EQ(Closest("rn", commands), "run");
  EXPECT_EQ(Closest("valdiate", commands), "validate");
  EXPECT_EQ(Closest("reprot", commands), "report");
  EXPECT_FALSE(Closest("frobnicate", commands).has_value());
  EXPECT_FALSE(Closest("x", {}).has_value());
  const std::vector<std::string> flags = {"--episodes", "--seed", "--policy", "--transport"};
  EXPECT_EQ(Closest("--episdoes", flags), "--episodes");
  EXPECT_EQ(Closest("--sed", flags), "--seed");
  EXPECT_FALSE(Closest("--verbose", flags).has_value());
}

}  // namespace
}  // namespace swarm::cli
