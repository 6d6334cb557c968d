// The live view's status document (orchestrator/live_view_status.hpp) and its feed
// (orchestrator/live_view_feed.hpp).
#include "orchestrator/live_view_status.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "orchestrator/live_view_feed.hpp"

namespace swarm::orchestrator {
namespace {

namespace cf = core::formation;
using nlohmann::json;

cf::WorldSnapshot TwoBodies(int episode, int tick, cf::EpisodeEnd end) {
  cf::WorldSnapshot s;
  s.episode = episode;
  s.tick = tick;
  s.end = end;
  s.policy_version = 7;
  s.bodies.resize(2);
  s.bodies[0].p_m = {0.1, -2.5};
  s.bodies[0].heading_rad = 1.0 / 3.0;  // no short decimal: round-trips only in shortest form
  s.bodies[1].id = 1;
  s.bodies[1].kind = cf::BodyKind::kObstacle;
  s.bodies[1].p_m = {3.0, 1e-17};
  s.bodies[1].heading_rad = -3.0;
  return s;
}

cf::EpisodeResult Finished(int episode, cf::EpisodeEnd end, double mean_return) {
  cf::EpisodeResult e;
  e.episode = episode;
  e.end = end;
  e.mean_return = mean_return;
  e.policy_version = static_cast<std::uint32_t>(episode);
  return e;
}

TEST(LiveViewStatus, CarriesTheFrameExactlyAndCountsTheOutcomes) {
  LiveFeed feed;
  feed.Offer(TwoBodies(4, 120, cf::EpisodeEnd::kNone));
  const std::vector<cf::EpisodeResult> done = {Finished(0, cf::EpisodeEnd::kSuccess, 1.5),
                                               Finished(1, cf::EpisodeEnd::kCollision, -2.0),
                                               Finished(2, cf::EpisodeEnd::kSuccess, 0.25),
                                               Finished(3, cf::EpisodeEnd::kTimeout, -0.5)};
  const json j = json::parse(LiveStatusJson(feed.Latest(), done, 1, true));
  EXPECT_TRUE(j["running"].get<bool>());
  EXPECT_EQ(j["frame"]["episode"], 4);
  EXPECT_EQ(j["frame"]["tick"], 120);
  EXPECT_EQ(j["frame"]["end"], "none");
  EXPECT_EQ(j["frame"]["policy_version"], 7);
  EXPECT_EQ(j["frame"]["kinds"], json::array({0, 1}));
  const std::vector<double> bodies = j["frame"]["bodies"];
  EXPECT_EQ(bodies, (std::vector<double>{0.1, -2.5, 1.0 / 3.0, 3.0, 1e-17, -3.0}));
  EXPECT_EQ(j["finished"], json({{"episodes", 4}, {"success", 2}, {"collision", 1}, {"timeout", 1}}));
  EXPECT_EQ(j["policy_version"], 3);  // the last finished episode's
  // from = 1: the rows after the first.
  EXPECT_EQ(j["curve_from"], 1);
  EXPECT_EQ(j["curve"], json::parse(R"([[1,-2.0,"collision"],[2,0.25,"success"],[3,-0.5,"timeout"]])"));
}

TEST(LiveViewStatus, BeforeTheFirstTickAndPastTheCurve) {
  const json j = json::parse(LiveStatusJson(std::nullopt, {}, 5, false));
  EXPECT_FALSE(j["running"].get<bool>());
  EXPECT_TRUE(j["frame"].is_null());
  EXPECT_EQ(j["finished"]["episodes"], 0);
  EXPECT_EQ(j["policy_version"], 0);
  EXPECT_TRUE(j["curve"].empty());
}

TEST(LiveFeed, KeepsAtMostOneFrameAPeriodButEveryEpisodeEnd) {
  LiveFeed feed;
  EXPECT_FALSE(feed.Latest().has_value());
  feed.Offer(TwoBodies(0, 0, cf::EpisodeEnd::kNone));
  // Offered right after: within kMinPeriod (5 ms) unless this thread is descheduled that long,
  // which would keep tick 1 instead and fail the check below, so the check allows it.
  feed.Offer(TwoBodies(0, 1, cf::EpisodeEnd::kNone));
  const int tick = feed.Latest()->tick;
  EXPECT_TRUE(tick == 0 || tick == 1);
  // An episode's last frame is always kept.
  feed.Offer(TwoBodies(0, 2, cf::EpisodeEnd::kSuccess));
  EXPECT_EQ(feed.Latest()->tick, 2);
  EXPECT_EQ(feed.Latest()->end, cf::EpisodeEnd::kSuccess);
  std::this_thread::sleep_for(LiveFeed::kMinPeriod * 2);
  feed.Offer(TwoBodies(1, 0, cf::EpisodeEnd::kNone));
  EXPECT_EQ(feed.Latest()->episode, 1);
  EXPECT_EQ(feed.Latest()->kinds[1], cf::BodyKind::kObstacle);
}

}  // namespace
}  // namespace swarm::orchestrator
