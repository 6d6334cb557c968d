#include <gtest/gtest.h>

#include <string>

#include "core/config/run_config.hpp"
#include "core/config/scenario_config.hpp"

namespace swarm::core::config {
namespace {

RunConfig Valid() {
  RunConfig c;
  FormationConfig f;
  f.goal_m = {2.0, 0.0};
  for (double y : {-0.3, 0.3}) f.robots.push_back({{0.0, y}, 0.1});
  c.scenario.formations.push_back(f);
  return c;
}

// The issues of `c` must include one for `field`.
::testing::AssertionResult HasIssue(const RunConfig& c, const std::string& field) {
  const ConfigIssues issues = Validate(c);
  std::string all;
  for (const ConfigIssue& i : issues) {
    if (i.field == field) return ::testing::AssertionSuccess();
    all += ToString(i) + "; ";
  }
  return ::testing::AssertionFailure() << "no issue for " << field << ", got: " << all;
}

TEST(ValidateTest, DefaultsWithOneFormationAreValid) { EXPECT_TRUE(Validate(Valid()).empty()); }

TEST(ValidateTest, RejectsNonPositiveRadius) {
  RunConfig c = Valid();
  c.scenario.formations[0].robots[1].radius_m = 0.0;
  EXPECT_TRUE(HasIssue(c, "scenario.formations[0].robots[1].radius_m"));
  c.scenario.formations[0].robots[1].radius_m = -0.1;
  EXPECT_TRUE(HasIssue(c, "scenario.formations[0].robots[1].radius_m"));
  c = Valid();
  c.scenario.obstacles.radius_m = 0.0;
  EXPECT_TRUE(HasIssue(c, "scenario.obstacles.radius_m"));
}

TEST(ValidateTest, RejectsNonPositiveSpeed) {
  RunConfig c = Valid();
  c.scenario.unicycle.v_max_mps = 0.0;
  EXPECT_TRUE(HasIssue(c, "scenario.unicycle.v_max_mps"));
  c = Valid();
  c.scenario.obstacles.speed_mps = -1.0;
  EXPECT_TRUE(HasIssue(c, "scenario.obstacles.speed_mps"));
}

TEST(ValidateTest, RejectsNonPositiveTimeStep) {
  RunConfig c = Valid();
  c.scenario.dt_s = 0.0;
  EXPECT_TRUE(HasIssue(c, "scenario.dt_s"));
  c.scenario.dt_s = std::nan("");
  EXPECT_TRUE(HasIssue(c, "scenario.dt_s"));
}

TEST(ValidateTest, RejectsAGraphWithoutSpanningTree) {
  RunConfig c = Valid();
  c.scenario.formations[0].topology = control::Topology::kCustom;
  c.scenario.formations[0].adjacency = {{0.0, 0.0}, {0.0, 0.0}};
  EXPECT_TRUE(HasIssue(c, "scenario.formations[0].adjacency"));
  c.scenario.formations[0].adjacency = {{0.0, 0.0}, {1.0, 0.0}};
  EXPECT_TRUE(Validate(c).empty());
}

TEST(ValidateTest, RejectsBadAdjacencyShapeAndEntries) {
  RunConfig c = Valid();
  c.scenario.formations[0].topology = control::Topology::kCustom;
  c.scenario.formations[0].adjacency = {{0.0, 1.0}};
  EXPECT_TRUE(HasIssue(c, "scenario.formations[0].adjacency"));
  c.scenario.formations[0].adjacency = {{0.0, -1.0}, {1.0, 0.0}};
  EXPECT_TRUE(HasIssue(c, "scenario.formations[0].adjacency[0][1]"));
  c = Valid();
  c.scenario.formations[0].adjacency = {{0.0, 1.0}, {1.0, 0.0}};  // named topology + matrix
  EXPECT_TRUE(HasIssue(c, "scenario.formations[0].adjacency"));
}

TEST(ValidateTest, RejectsPatternAndCountMismatch) {
  RunConfig c = Valid();
  c.scenario.obstacles.count = 3;  // pattern none
  EXPECT_TRUE(HasIssue(c, "scenario.obstacles.count"));
  c.scenario.obstacles.pattern = ObstaclePattern::kSide;
  EXPECT_TRUE(Validate(c).empty());
  c.scenario.obstacles.count = 0;
  EXPECT_TRUE(HasIssue(c, "scenario.obstacles.count"));
}

TEST(ValidateTest, RejectsTooManyParticipants) {
  RunConfig c = Valid();
  FormationConfig big;
  for (int i = 0; i < kMaxParticipants - 5 - 2 + 1; ++i)
    big.robots.push_back({{i * 0.5, 5.0}, 0.1});
  c.scenario.formations.push_back(big);
  EXPECT_EQ(ParticipantCount(c.scenario, c.deployment), kMaxParticipants + 1);
  EXPECT_TRUE(HasIssue(c, "scenario.formations"));
  // Two robots per agent process halve the agent participants: the run fits.
  c.deployment.robots_per_process = 2;
  EXPECT_TRUE(Validate(c).empty());
  c.deployment.robots_per_process = 1;
  c.scenario.formations[1].robots.pop_back();
  EXPECT_TRUE(Validate(c).empty());
}

TEST(ValidateTest, RobotsPerProcessIsAtLeastOneAndNeedNotDivideTheRobots) {
  RunConfig c = Valid();
  const int robots = RobotCount(c.scenario);
  c.deployment.robots_per_process = robots + 3;  // one process holds them all
  EXPECT_TRUE(Validate(c).empty());
  EXPECT_EQ(AgentProcessCount(robots, c.deployment), 1);
  EXPECT_EQ(AgentProcessCount(10, {4}), 3);  // 4 + 4 + 2
  EXPECT_EQ(AgentProcessCount(8, {4}), 2);
  for (int bad : {0, -1}) {
    c.deployment.robots_per_process = bad;
    EXPECT_TRUE(HasIssue(c, "deployment.robots_per_process")) << bad;
  }
}

TEST(ValidateTest, RejectsEmptyFormationsAndRobots) {
  RunConfig c = Valid();
  c.scenario.formations[0].robots.clear();
  EXPECT_TRUE(HasIssue(c, "scenario.formations[0].robots"));
  c.scenario.formations.clear();
  EXPECT_TRUE(HasIssue(c, "scenario.formations"));
}

TEST(ValidateTest, RejectsBadRunAndRuntimeFields) {
  RunConfig c = Valid();
  c.run.episodes = 0;
  c.runtime.tick_hz = 0.0;
  c.runtime.command_timeout_ms = 0;
  c.runtime.neighbour_timeout_ms = -5;
  c.runtime.discovery_timeout_s = 0.0;
  c.runtime.domain_id = 231;
  for (const char* f :
       {"run.episodes", "runtime.tick_hz", "runtime.command_timeout_ms",
        "runtime.neighbour_timeout_ms", "runtime.discovery_timeout_s", "runtime.domain_id"}) {
    EXPECT_TRUE(HasIssue(c, f));
  }
}

TEST(ValidateTest, RejectsSizesAndTimeoutsBeyondTheLimits) {
  RunConfig c = Valid();
  c.run.episodes = kMaxEpisodes + 1;
  c.scenario.max_steps = kMaxSteps + 1;
  c.scenario.obstacles.count = kMaxObstacles + 1;
  c.runtime.command_timeout_ms = kMaxTimeoutMs + 1;
  c.runtime.discovery_timeout_s = 1e12;  // would overflow a nanosecond clock
  c.runtime.tick_hz = 1e9;
  for (const char* f : {"run.episodes", "scenario.max_steps", "scenario.obstacles.count",
                        "runtime.command_timeout_ms", "runtime.discovery_timeout_s",
                        "runtime.tick_hz"}) {
    EXPECT_TRUE(HasIssue(c, f)) << f;
  }
  RunConfig at_limits = Valid();
  at_limits.run.episodes = kMaxEpisodes;
  at_limits.scenario.max_steps = kMaxSteps;
  EXPECT_TRUE(Validate(at_limits).empty());
}

TEST(ValidateTest, NeighbourTimeoutMustBeShorterThanTheCommandTimeout) {
  RunConfig c = Valid();
  c.runtime.command_timeout_ms = 300;
  c.runtime.neighbour_timeout_ms = 300;
  EXPECT_TRUE(HasIssue(c, "runtime.neighbour_timeout_ms"));
  c.runtime.neighbour_timeout_ms = 299;
  EXPECT_FALSE(HasIssue(c, "runtime.neighbour_timeout_ms"));
}

TEST(ValidateTest, RejectsOutOfRangeGains) {
  RunConfig c = Valid();
  c.scenario.consensus.alpha = 1.5;
  c.scenario.consensus.gamma = 0.0;
  c.scenario.consensus.beta = -1.0;
  EXPECT_TRUE(HasIssue(c, "scenario.consensus.alpha"));
  EXPECT_TRUE(HasIssue(c, "scenario.consensus.gamma"));
  EXPECT_TRUE(HasIssue(c, "scenario.consensus.beta"));
}

TEST(ValidateTest, NamesRoundTrip) {
  for (PolicyKind k : {PolicyKind::kConsensus, PolicyKind::kScripted, PolicyKind::kOrca,
                       PolicyKind::kBnlIds, PolicyKind::kBnlTs, PolicyKind::kDqn}) {
    EXPECT_EQ(PolicyKindFromName(PolicyKindName(k)), k);
  }
  EXPECT_TRUE(IsLearned(PolicyKind::kBnlIds));
  EXPECT_FALSE(IsLearned(PolicyKind::kOrca));
  for (ObstaclePattern p :
       {ObstaclePattern::kNone, ObstaclePattern::kOpposite, ObstaclePattern::kSide,
        ObstaclePattern::kSpread, ObstaclePattern::kRandomCrossing}) {
    EXPECT_EQ(ObstaclePatternFromName(ObstaclePatternName(p)), p);
  }
  EXPECT_FALSE(PolicyKindFromName("bnl").has_value());
  EXPECT_FALSE(ObstaclePatternFromName("circle").has_value());
  EXPECT_FALSE(RuntimeModeFromName("fast").has_value());
  EXPECT_EQ(LearningModeFromName(LearningModeName(LearningMode::kAsync)), LearningMode::kAsync);
  EXPECT_EQ(ModelSharingFromName("per_robot"), ModelSharing::kPerRobot);
  EXPECT_FALSE(ModelSharingFromName("each").has_value());
}

TEST(ValidateTest, ObstacleMixEntriesMatchTheObstacleShape) {
  RunConfig c = Valid();
  c.scenario.obstacles.pattern = ObstaclePattern::kOpposite;
  c.scenario.obstacles.count = 2;
  ObstaclesConfig side = c.scenario.obstacles;
  side.pattern = ObstaclePattern::kSide;
  c.scenario.obstacle_mix = {c.scenario.obstacles, side};
  EXPECT_TRUE(Validate(c).empty());
  c.scenario.obstacle_mix[1].count = 3;
  EXPECT_TRUE(HasIssue(c, "scenario.obstacle_mix[1].count"));
  c.scenario.obstacle_mix[1].count = 2;
  c.scenario.obstacle_mix[1].radius_m = 0.2;
  EXPECT_TRUE(HasIssue(c, "scenario.obstacle_mix[1].radius_m"));
  c.scenario.obstacle_mix[1].radius_m = 0.1;
  c.scenario.obstacle_mix[1].speed_mps = -1.0;
  EXPECT_TRUE(HasIssue(c, "scenario.obstacle_mix[1].speed_mps"));
}

TEST(ValidateTest, LearningFieldsAreRangeChecked) {
  RunConfig c = Valid();
  c.learning.discount = 1.5;
  EXPECT_TRUE(HasIssue(c, "learning.discount"));
  c = Valid();
  c.learning.v_min = 1.0;
  c.learning.v_max = -1.0;
  EXPECT_TRUE(HasIssue(c, "learning.v_max"));
  c = Valid();
  c.learning.hidden_sizes = {64, 0};
  EXPECT_TRUE(HasIssue(c, "learning.hidden_sizes[1]"));
  c = Valid();
  c.learning.batch_size = 0;
  EXPECT_TRUE(HasIssue(c, "learning.batch_size"));
  c = Valid();
  c.learning.prior_a0 = 1.0;  // b/(a-1) needs a > 1
  EXPECT_TRUE(HasIssue(c, "learning.prior_a0"));
  c = Valid();
  c.learning.lr_end = 1.0;
  EXPECT_TRUE(HasIssue(c, "learning.lr_end"));
}

TEST(ValidateTest, ShieldAnnealAndCounterfactualCutoffNeedWhatTheyModify) {
  RunConfig c = Valid();
  c.learning.shield_anneal = {true, 100, 200};
  EXPECT_TRUE(HasIssue(c, "learning.shield_anneal"));  // no shield to anneal
  c.learning.safety_shield.enabled = true;
  EXPECT_TRUE(Validate(c).empty());
  c.learning.shield_anneal.to_episode = 100;
  EXPECT_TRUE(HasIssue(c, "learning.shield_anneal.to_episode"));
  c = Valid();
  c.learning.safety_shield.enabled = true;
  c.learning.veto_counterfactual_within_s = 0.2;
  EXPECT_TRUE(HasIssue(c, "learning.veto_counterfactual_within_s"));  // no counterfactuals
  c.learning.veto_counterfactuals = true;
  EXPECT_TRUE(Validate(c).empty());
  c.learning.veto_counterfactual_within_s = 0.0;
  EXPECT_TRUE(HasIssue(c, "learning.veto_counterfactual_within_s"));  // must be > 0
}

}  // namespace
}  // namespace swarm::core::config
