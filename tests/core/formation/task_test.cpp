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

TEST(ObservationTest, OwnStateThenOthersInIdOrder) {
  const config::ScenarioConfig s = TwoFormations();
  const ScenarioLayout l = BuildLayout(s);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < l.BodyCount(); ++i) p.push_back({1.0 * i, 2.0 * i});
  const WorldSnapshot snap = SnapshotAt(l, p);
  const Eigen::VectorXd obs = BuildObservation(l, 0.5, snap, 3);
  ASSERT_EQ(obs.size(), 9 + 5 * 6);  // paper VII-D with 8 bodies gives 44
  EXPECT_EQ(ObservationSize(8), 44);
  EXPECT_DOUBLE_EQ(obs(0), 3.0);
  EXPECT_DOUBLE_EQ(obs(1), 6.0);
  EXPECT_DOUBLE_EQ(obs(4), 0.2);
  EXPECT_DOUBLE_EQ(obs(5), 5.0);  // goal x of robot 3
  EXPECT_DOUBLE_EQ(obs(7), 0.5);
  EXPECT_DOUBLE_EQ(obs(8), 0.03);
  // Others: 0, 1, 2, 4, 5, 6.
  const int others[] = {0, 1, 2, 4, 5, 6};
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(obs(9 + 5 * k), 1.0 * others[k]);
    EXPECT_DOUBLE_EQ(obs(9 + 5 * k + 2), 0.1 * others[k]);
  }
  EXPECT_THROW(BuildObservation(l, 0.5, snap, 5), std::invalid_argument);  // an obstacle
}

TEST(ActionSetTest, IndexingAndNeutralAction) {
  const config::ActionSetConfig c;
  const ActionSet a(c);
  EXPECT_EQ(a.Size(), 15);
  const control::UnicycleCommand x = a.Correction(1 * 5 + 3);
  EXPECT_DOUBLE_EQ(x.v_mps, c.speed_deltas_mps[1]);
  EXPECT_DOUBLE_EQ(x.dpsi_rad, c.heading_deltas_rad[3]);
  const control::UnicycleCommand n = a.Correction(a.NeutralIndex());
  EXPECT_EQ(n.v_mps, 0.0);
  EXPECT_EQ(n.dpsi_rad, 0.0);
  EXPECT_THROW(a.Correction(15), std::out_of_range);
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
