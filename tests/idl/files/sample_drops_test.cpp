// The drop-reason table: one name per reason, counts that add and subtract by reason, and the
// JSON object of metrics.json (an older file without it reads as zeros).
#include "idl/files/sample_drops.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace swarm::runfiles {
namespace {

TEST(SampleDropsTest, EveryReasonHasItsOwnName) {
  std::set<std::string> names;
  for (std::size_t r = 0; r < kDropReasonCount; ++r) {
    names.insert(std::string(DropReasonName(static_cast<DropReason>(r))));
  }
  EXPECT_EQ(names.size(), kDropReasonCount);
  EXPECT_EQ(DropReasonName(DropReason::kNotPositiveDefinite), "not_positive_definite");
  EXPECT_EQ(DropReasonName(DropReason::kForeign), "foreign");
}

TEST(SampleDropsTest, CountsAddSubtractAndRoundTripThroughJson) {
  DropCounts a;
  a[DropReason::kShape] = 2;
  a[DropReason::kPrior] = 1;
  DropCounts b;
  b[DropReason::kShape] = 3;
  b[DropReason::kForeign] = 4;
  DropCounts sum = a;
  sum += b;
  EXPECT_EQ(sum.Total(), 10u);
  EXPECT_EQ(sum[DropReason::kShape], 5u);
  EXPECT_EQ(sum.Since(a), b);
  const nlohmann::json j = DropCountsToJson(sum);
  EXPECT_EQ(j.size(), kDropReasonCount);  // zeros included
  EXPECT_EQ(j["range"], 0);
  EXPECT_EQ(j["foreign"], 4);
  EXPECT_EQ(DropCountsFromJson(j), sum);
  EXPECT_EQ(DropCountsFromJson(nlohmann::json::object()), DropCounts{});
  EXPECT_THROW(DropCountsFromJson({{"shape", "many"}}), nlohmann::json::exception);
}

}  // namespace
}  // namespace swarm::runfiles
