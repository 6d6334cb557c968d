// The world -> orchestrator report file: every field survives the round trip.
#include "idl/files/run_stats.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

namespace swarm::runfiles {
namespace {

TEST(RunStats, JsonRoundTripKeepsEveryFieldAndInfinity) {
  WorldRunStats s;
  s.metrics.episodes = 3;
  s.metrics.success_rate = 2.0 / 3.0;
  s.metrics.ticks = 123456789012;
  s.metrics.min_separation_m = std::numeric_limits<double>::infinity();
  s.metrics.mean_time_to_goal_s = std::numeric_limits<double>::quiet_NaN();  // no success
  s.metrics.mean_formation_error_m = 0.1 + 0.2;
  s.discovery_seconds = 1.25;
  s.tick_latency_p99_us = 987.5;
  s.held_commands = 7;
  s.missed_neighbour_states = 11;
  s.latency_histogram_us = {0, 3, 5, 0, 1};
  s.world_starts = 2;
  s.unresponsive_events = 4;
  s.unresponsive_at_end = {1, 3};
  s.peak_command_writers = 64;
  s.mode = "realtime";
  s.dropped_by_reason[DropReason::kNonFinite] = 3;
  s.dropped_by_reason[DropReason::kForeign] = 5;
  s.dropped_samples = 8;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bnl_run_stats_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "s.json";
  WriteWorldRunStats(s, path);
  const WorldRunStats r = ReadWorldRunStats(path);
  EXPECT_EQ(r.metrics.episodes, 3);
  EXPECT_EQ(r.metrics.success_rate, s.metrics.success_rate);  // exact: JSON keeps 17 digits
  EXPECT_EQ(r.metrics.ticks, s.metrics.ticks);
  EXPECT_TRUE(std::isinf(r.metrics.min_separation_m));
  EXPECT_TRUE(std::isnan(r.metrics.mean_time_to_goal_s));
  EXPECT_EQ(r.metrics.mean_formation_error_m, s.metrics.mean_formation_error_m);
  EXPECT_EQ(r.discovery_seconds, 1.25);
  EXPECT_EQ(r.tick_latency_p99_us, 987.5);
  EXPECT_EQ(r.held_commands, 7u);
  EXPECT_EQ(r.missed_neighbour_states, 11u);
  EXPECT_EQ(r.latency_histogram_us, s.latency_histogram_us);
  EXPECT_EQ(r.world_starts, 2u);
  EXPECT_EQ(r.unresponsive_events, 4u);
  EXPECT_EQ(r.unresponsive_at_end, (std::vector<int>{1, 3}));
  EXPECT_EQ(r.peak_command_writers, 64u);
  EXPECT_EQ(r.mode, "realtime");
  EXPECT_EQ(r.dropped_samples, 8u);
  EXPECT_EQ(r.dropped_by_reason, s.dropped_by_reason);
  EXPECT_THROW(ReadWorldRunStats(path.string() + ".missing"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarm::runfiles
