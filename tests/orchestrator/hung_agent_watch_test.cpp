// Rule 2 of the hung-agent watch (orchestrator/hung_agent_watch.hpp), fed synthetic polls: an
// agent that stops answering while the world waits and the CPU is there is hung after the
// window; one that is late for want of a CPU, one still discovering, one at tick 0 or between
// episodes is not.
#include "orchestrator/hung_agent_watch.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <optional>

namespace swarm::orchestrator {
namespace {

using runfiles::TickPosition;
using std::chrono::milliseconds;

constexpr auto kAfter = milliseconds(350);

// Polls of one agent every 20 ms (the watch's period) from t0.
struct Polls {
  explicit Polls(bool judge_tick_zero = false) : rule(kAfter, judge_tick_zero) {}
  NoProgressRule rule;
  WatchClock::time_point t0{};
  ThreadTimes times;  // what the /proc reader returns next
  int polls{0};

  // One poll at t0 + 20 ms * polls.
  bool Poll(std::optional<TickPosition> awaited, std::optional<TickPosition> answered) {
    const WatchClock::time_point now = t0 + milliseconds(20) * polls++;
    return rule.Hung(now, awaited, answered, [&] { return times; });
  }
  // Polls `ms` long with the same readings; the first poll that finds it hung, or -1.
  int PollFor(int ms, std::optional<TickPosition> awaited, std::optional<TickPosition> answered,
              ThreadTimes per_poll = {}) {
    for (int i = 0; i < ms / 20; ++i) {
      times.run_ns += per_poll.run_ns;
      times.wait_ns += per_poll.wait_ns;
      if (Poll(awaited, answered)) return i;
    }
    return -1;
  }
};

TEST(NoProgressRuleTest, AnAgentThatStopsAnsweringIsHungAfterTheWindow) {
  Polls p;
  EXPECT_FALSE(p.Poll(TickPosition{0, 4}, TickPosition{0, 3}));  // the process's first poll
  EXPECT_FALSE(p.Poll(TickPosition{0, 5}, TickPosition{0, 5}));  // answers: its own progress
  // Then no answer to tick 6: the first poll that finds it behind opens the window, and the
  // 18th after it (360 ms, the first poll >= 350 ms later) finds it hung.
  const int hung_at = p.PollFor(1000, TickPosition{0, 6}, TickPosition{0, 5});
  EXPECT_EQ(hung_at, 18);
}

TEST(NoProgressRuleTest, ProgressRestartsTheWindow) {
  Polls p;
  p.Poll(TickPosition{0, 1}, TickPosition{0, 1});
  p.Poll(TickPosition{0, 2}, TickPosition{0, 2});
  // Behind for 300 ms at a time, then one answer: never 350 ms without progress.
  for (int tick = 3; tick < 10; ++tick) {
    EXPECT_EQ(p.PollFor(300, TickPosition{0, tick}, TickPosition{0, tick - 1}), -1);
  }
}

TEST(NoProgressRuleTest, AStarvedAgentIsLateNotHung) {
  Polls p;
  p.Poll(TickPosition{0, 1}, TickPosition{0, 1});
  p.Poll(TickPosition{0, 2}, TickPosition{0, 2});
  // Its threads wait 10 ms of every 20 for a CPU (a busy machine) and run 1 ms: not hung, for
  // as long as that lasts.
  EXPECT_EQ(p.PollFor(3000, TickPosition{0, 3}, TickPosition{0, 2}, {1'000'000, 10'000'000}), -1);
  // Once it has the CPU again and still does not answer, it is hung within one more window
  // (plus the one that was open when the load lifted).
  const int hung_at = p.PollFor(1000, TickPosition{0, 3}, TickPosition{0, 2});
  EXPECT_GE(hung_at, 0);
  EXPECT_LE(hung_at, 2 * 350 / 20);
}

TEST(NoProgressRuleTest, AnAgentThatRunsWithoutAnsweringIsHungEvenWhenItWaitsForCPU) {
  // A livelock on a busy machine: it waits for a CPU half the time and spins the other half.
  Polls p;
  p.Poll(TickPosition{0, 1}, TickPosition{0, 1});
  p.Poll(TickPosition{0, 2}, TickPosition{0, 2});
  const int hung_at =
      p.PollFor(1000, TickPosition{0, 3}, TickPosition{0, 2}, {10'000'000, 10'000'000});
  EXPECT_EQ(hung_at, 18);
}

TEST(NoProgressRuleTest, ADiscoveringOrReplacedAgentIsNotJudged) {
  Polls p;
  // Never answered since it started: the file is empty, or still holds the answer of the
  // process this one replaced (the same value at every poll).
  EXPECT_EQ(p.PollFor(2000, TickPosition{3, 40}, std::nullopt), -1);
  Polls replaced;
  EXPECT_EQ(replaced.PollFor(2000, TickPosition{3, 40}, TickPosition{3, 12}), -1);
}

TEST(NoProgressRuleTest, TickZeroOfALearnedPolicyAndEpisodeEndsAreLeftToTheHeldRule) {
  // At tick 0 a learning agent may wait for its model; between episodes and at the run's end
  // the world waits for no answer.
  Polls p;
  p.Poll(TickPosition{0, 1}, TickPosition{0, 1});
  p.Poll(TickPosition{0, 9}, TickPosition{0, 9});
  EXPECT_EQ(p.PollFor(2000, TickPosition{1, 0}, TickPosition{0, 9}), -1);
  EXPECT_EQ(p.PollFor(2000, std::nullopt, TickPosition{0, 9}), -1);
  // Without a learned policy tick 0 is judged like any other.
  Polls scripted(/*judge_tick_zero=*/true);
  scripted.Poll(TickPosition{0, 1}, TickPosition{0, 1});
  scripted.Poll(TickPosition{0, 9}, TickPosition{0, 9});
  EXPECT_EQ(scripted.PollFor(2000, TickPosition{1, 0}, TickPosition{0, 9}), 18);
}

TEST(NoProgressRuleTest, OnlyLearnedPoliciesSpareTickZero) {
  core::config::RunConfig config;
  config.run.policy = core::config::PolicyKind::kScripted;
  EXPECT_TRUE(JudgesTickZero(config));
  config.run.policy = core::config::PolicyKind::kBnlIds;
  EXPECT_FALSE(JudgesTickZero(config));
}

TEST(NoProgressRuleTest, TheWindowIsTheNeighbourWaitPlusTheMargin) {
  core::config::RunConfig config;
  config.runtime.neighbour_timeout_ms = 200;
  EXPECT_EQ(NoProgressAfter(config), milliseconds(350));
}

}  // namespace
}  // namespace swarm::orchestrator
