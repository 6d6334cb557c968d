// Layout, observation, action set, reward and metrics of the formation task.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/formation/action_set.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/metrics.hpp"
#include "core/formation/observation.hpp"
#include "core/formation/reward.hpp"

namespace swarm::core::formation {
namespace {

config::ScenarioConfig TwoFormations() {
  config::ScenarioConfig s;
  config::FormationConfig a;
  a.goal_m = {5.0, 0.0};
  a.topology = control::Topology::kLeaderFollower;
  for (double y : {0.0, 0.5, -0.5}) a.robots.push_back({{0.0, y}, 0.1});
  config::FormationConfig b;
  b.start_m = {0.0, 3.0};
  b.goal_m = {5.0, 3.0};
  for (double x : {0.0, -0.5}) b.robots.push_back({{x, 0.0}, 0.2});
  s.formations = {a, b};
  s.obstacles.pattern = config::ObstaclePattern::kOpposite;
  s.obstacles.count = 2;
  return s;
}

WorldSnapshot SnapshotAt(const ScenarioLayout& layout, const std::vector<Eigen::Vector2d>& p) {
  WorldSnapshot s;
  for (int i = 0; i < layout.BodyCount(); ++i) {
    BodyState b;
    b.id = i;
    b.kind = i < layout.robot_count ? BodyKind::kRobot : BodyKind::kObstacle;
    b.p_m = p[i];
    b.v_mps = {0.1 * i, -0.1 * i};
    b.heading_rad = 0.01 * i;
    b.radius_m = i < layout.robot_count ? layout.robots[i].radius_m : 0.1;
    s.bodies.push_back(b);
  }
  for (int i = 0; i < layout.robot_count; ++i) s.robots.push_back({i, 0.0, false, false, false});
  return s;
}

TEST(LayoutTest, GlobalIdsNeighboursAndOffsets) {
  const ScenarioLayout l = BuildLayout(TwoFormations());
  EXPECT_EQ(l.robot_count, 5);
  EXPECT_EQ(l.obstacle_count, 2);
  EXPECT_EQ(l.formations[1].robot_ids, (std::vector<int>{3, 4}));
  ASSERT_EQ(l.robots[2].in_neighbours.size(), 1u);  // follower of leader 0
  EXPECT_EQ(l.robots[2].in_neighbours[0].robot_id, 0);
  EXPECT_EQ(l.robots[2].in_neighbours[0].d_m, Eigen::Vector2d(0.0, -0.5));
  EXPECT_TRUE(l.robots[0].in_neighbours.empty());
  ASSERT_EQ(l.robots[4].in_neighbours.size(), 1u);  // complete pair
  EXPECT_EQ(l.robots[4].in_neighbours[0].robot_id, 3);
  EXPECT_EQ(l.robots[4].goal_m, Eigen::Vector2d(4.5, 3.0));
  config::ScenarioConfig bad = TwoFormations();
  bad.dt_s = -1.0;
  EXPECT_THROW(BuildLayout(bad), std::invalid_argument);
}

// Hand-worked case: robot 0 at (1, 1) facing +y (psi = pi/2), goal (1, 3); robot 1 at (1, 0);
// obstacle 2 at (0, 1) moving +x at 0.4 m/s. In robot 0's frame (x forward = +y world, y left =
// -x world): the goal is (2, 0), the obstacle (0, 1) with relative velocity (0, -0.4) - the
// robot's own (0, 0.5) world velocity, and robot 1 is straight behind at (-1, 0).
TEST(ObservationTest, RobotFrameNearestFirstWithPadding) {
  config::ScenarioConfig s;
  config::FormationConfig f;
  f.goal_m = {1.0, 3.0};
  f.robots = {{{0.0, 0.0}, 0.1}, {{0.0, -3.0}, 0.2}};
  s.formations = {f};
  s.obstacles.pattern = config::ObstaclePattern::kSide;
  s.obstacles.count = 1;
  const ScenarioLayout l = BuildLayout(s);
  WorldSnapshot snap = SnapshotAt(l, {{1.0, 1.0}, {1.0, 0.0}, {0.0, 1.0}});
  snap.bodies[0].heading_rad = std::acos(-1.0) / 2;
  snap.bodies[0].v_mps = {0.0, 0.5};
  snap.bodies[1].v_mps = {0.0, 0.0};
  snap.bodies[2].v_mps = {0.4, 0.0};
  snap.bodies[2].radius_m = 0.1;
  const ObservationConfig config{3, 8.0, 3.0};
  Eigen::VectorXf obs;
  BuildObservation(config, l, 0.5, snap, 0, {0.3, -0.1}, &obs);
  ASSERT_EQ(obs.size(), kOwnStateSize + 3 * kOtherStateSize);
  EXPECT_EQ(ObservationSize(config), 41);
  const float tol = 1e-6f;
  const std::vector<float> own = {1.0f, 1.0f, 0.0f, 1.0f, 0.5f, 0.1f, 0.5f, 2.0f, 0.0f, 0.3f, -0.1f};
  for (int i = 0; i < kOwnStateSize; ++i) EXPECT_NEAR(obs[i], own[i], tol) << "own " << i;
  // Both others are 1 m away: ties go by id, so robot 1 first, then the obstacle.
  // Robot 1 recedes (closest approach now); the obstacle comes closest after 0.4 / 0.41 s, at
  // ||(0, 1) + (-0.5, -0.4) 0.4 / 0.41|| - 0.2 = 0.58086 m.
  const float t_cpa = 0.4f / 0.41f;
  const float c_cpa = std::sqrt(0.25f * t_cpa * t_cpa + (1.0f - 0.4f * t_cpa) * (1.0f - 0.4f * t_cpa)) - 0.2f;
  // Headings relative to robot 0's pi/2: robot 1 faces 0.01 rad, the obstacle 0.02 (SnapshotAt).
  const float h1 = 0.01f - static_cast<float>(std::acos(-1.0) / 2);
  const float h2 = 0.02f - static_cast<float>(std::acos(-1.0) / 2);
  const std::vector<float> robot1 = {-1.0f, 0.0f,   -0.5f, 0.0f, 0.2f,
                                     0.7f,  0.0f,   0.7f,  std::cos(h1), std::sin(h1)};
  const std::vector<float> obstacle = {0.0f, 1.0f, -0.5f, -0.4f, 0.1f, 0.8f, t_cpa, c_cpa,
                                       std::cos(h2), std::sin(h2)};
  for (int i = 0; i < kOtherStateSize; ++i) {
    EXPECT_NEAR(obs[kOwnStateSize + i], robot1[i], tol) << "robot 1, " << i;
    EXPECT_NEAR(obs[kOwnStateSize + kOtherStateSize + i], obstacle[i], tol) << "obstacle, " << i;
  }
  // The third slot is padding: a still body 8 m behind, clearance 8 - 0.1.
  const std::vector<float> pad = {-8.0f, 0.0f, 0.0f, 0.0f, 0.0f, 7.9f, 0.0f, 7.9f, 1.0f, 0.0f};
  for (int i = 0; i < kOtherStateSize; ++i) {
    EXPECT_NEAR(obs[kOwnStateSize + 2 * kOtherStateSize + i], pad[i], 1e-5f) << "pad " << i;
  }
  EXPECT_THROW(BuildObservation(config, l, 0.5, snap, 2, {}, &obs), std::invalid_argument);
}

TEST(ObservationTest, KeepsOnlyTheNearestBodies) {
  const config::ScenarioConfig s = TwoFormations();
  const ScenarioLayout l = BuildLayout(s);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < l.BodyCount(); ++i) p.push_back({1.0 * i, 0.0});
  const WorldSnapshot snap = SnapshotAt(l, p);
  Eigen::VectorXf obs;
  BuildObservation({2, 10.0, 3.0}, l, 0.5, snap, 3, {}, &obs);
  // Robot 3 at x = 3 (heading 0.03 rad): nearest are bodies 2 and 4 (1 m), then 1 and 5.
  const int base = kOwnStateSize;
  EXPECT_NEAR(obs[base + 5], 1.0f - 0.2f - 0.1f, 1e-6f);               // body 2: r = 0.1
  EXPECT_NEAR(obs[base + kOtherStateSize + 5], 1.0f - 0.2f - 0.2f, 1e-6f);  // body 4: r = 0.2
  EXPECT_LT(obs[base], 0.0f);                                              // body 2 is behind
  EXPECT_GT(obs[base + kOtherStateSize], 0.0f);                            // body 4 ahead
}

TEST(ActionSetTest, IndexingAndNeutralAction) {
  const config::ActionSetConfig c;
  const ActionSet a(c);
  EXPECT_EQ(a.Size(), 20);
  const control::UnicycleCommand x = a.Correction(1 * 5 + 3);
  EXPECT_DOUBLE_EQ(x.v_mps, c.speed_deltas_mps[1]);
  EXPECT_DOUBLE_EQ(x.dpsi_rad, c.heading_deltas_rad[3]);
  const control::UnicycleCommand n = a.Correction(a.NeutralIndex());
  EXPECT_EQ(n.v_mps, 0.0);
  EXPECT_EQ(n.dpsi_rad, 0.0);
  EXPECT_THROW(a.Correction(20), std::out_of_range);
  EXPECT_THROW(ActionSet(config::ActionSetConfig{{}, {0.0}}), std::invalid_argument);
}

TEST(RewardTest, Eq16WithTheStrictCollisionCondition) {
  const config::RewardConfig r;
  EXPECT_EQ(StepReward(r, true, true, false), -0.25);
  EXPECT_EQ(StepReward(r, false, true, false), 1.0);
  EXPECT_EQ(StepReward(r, false, false, false), -0.01);
  EXPECT_EQ(StepReward(r, false, false, true), 0.0);
  EXPECT_TRUE(DiscsOverlap({0.0, 0.0}, 0.1, {0.19, 0.0}, 0.1));
  EXPECT_FALSE(DiscsOverlap({0.0, 0.0}, 0.1, {0.21, 0.0}, 0.1));
  EXPECT_NEAR(DiscClearance({0.0, 0.0}, 0.1, {0.3, 0.4}, 0.2), 0.2, 1e-15);
}

TEST(MetricsTest, FormationErrorAndMinSeparationClosedForm) {
  const config::ScenarioConfig s = TwoFormations();
  const ScenarioLayout l = BuildLayout(s);
  // Formation 0 exactly in shape, formation 1 stretched by 0.3 m along x; obstacles far away.
  std::vector<Eigen::Vector2d> p{{1.0, 1.0},  {1.0, 1.5}, {1.0, 0.5},  {0.0, 3.0},
                                 {-0.8, 3.0}, {9.0, 9.0}, {-9.0, -9.0}};
  const WorldSnapshot snap = SnapshotAt(l, p);
  // Edges: 1<-0, 2<-0 (error 0), 3<-4, 4<-3 (error 0.3 each): mean 0.6 / 4.
  EXPECT_NEAR(FormationError(l, snap), 0.15, 1e-12);
  // Closest pair: robots 0-1 (and 0-2): 0.5 - 0.2 = 0.3.
  EXPECT_NEAR(MinSeparation(snap), 0.3, 1e-12);
}

TEST(MetricsTest, AggregateRates) {
  std::vector<EpisodeResult> e(4);
  e[0].end = EpisodeEnd::kSuccess;
  e[0].time_to_goal_s = 10.0;
  e[1].end = EpisodeEnd::kSuccess;
  e[1].time_to_goal_s = 20.0;
  e[2].end = EpisodeEnd::kCollision;
  e[3].end = EpisodeEnd::kTimeout;
  for (int i = 0; i < 4; ++i) {
    e[i].ticks = 10 * (i + 1);
    e[i].mean_formation_error_m = 0.1 * (i + 1);
    e[i].min_separation_m = 1.0 - 0.2 * i;
  }
  const RunMetrics m = Aggregate(e);
  EXPECT_EQ(m.episodes, 4);
  EXPECT_DOUBLE_EQ(m.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(m.collision_rate, 0.25);
  EXPECT_DOUBLE_EQ(m.timeout_rate, 0.25);
  EXPECT_DOUBLE_EQ(m.mean_time_to_goal_s, 15.0);
  EXPECT_NEAR(m.mean_formation_error_m, 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(m.min_separation_m, 0.4);
  EXPECT_EQ(m.ticks, 100);
  EXPECT_EQ(Aggregate({}).episodes, 0);
}

}  // namespace
}  // namespace swarm::core::formation
