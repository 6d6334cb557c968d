// The learned policy's bookkeeping: transitions from consecutive snapshots, the training reward,
// terminal flags, arrival, frozen evaluation, the n-step posterior updates; and the experience
// outbox's batches.
#include "robot_agent/learned_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/control/consensus.hpp"
#include "core/formation/action_set.hpp"
#include "core/formation/learning_setup.hpp"
#include "core/formation/lookahead_planner.hpp"
#include "core/formation/observation.hpp"
#include "core/formation/safety_shield.hpp"
#include "core/learning/n_step.hpp"
#include "core/learning/q_learner.hpp"
#include "robot_agent/experience_outbox.hpp"
#include "robot_agent/robot_agent.hpp"
#include "tests/core/learning/n_step_agreement.hpp"

namespace swarm::robot_agent {
namespace {

namespace cf = core::formation;

core::config::RunConfig TwoRobots() {
  core::config::RunConfig c;
  core::config::FormationConfig f;
  f.start_m = {-1.0, 0.0};
  f.goal_m = {1.0, 0.0};
  for (double y : {-0.3, 0.3}) f.robots.push_back({{0.0, y}, 0.1});
  c.scenario.formations.push_back(f);
  c.scenario.obstacles.pattern = core::config::ObstaclePattern::kOpposite;
  c.scenario.obstacles.count = 1;
  c.run.policy = core::config::PolicyKind::kBnlIds;
  c.learning.hidden_sizes = {8, 8};
  c.learning.observation_bodies = 2;
  c.learning.correction_cost = 0.5;
  c.learning.formation_cost = 0.0;
  c.learning.collision_reward = -3.0;
  return c;
}

// A snapshot of the two robots and the obstacle at tick `tick` with robot 0's status.
cf::WorldSnapshot Snap(int episode, int tick, double reward, bool collided, bool at_goal,
                       cf::EpisodeEnd end = cf::EpisodeEnd::kNone) {
  cf::WorldSnapshot s;
  s.episode = episode;
  s.tick = tick;
  s.end = end;
  s.bodies.push_back({0, cf::BodyKind::kRobot, {-1.0 + 0.1 * tick, -0.3}, {0.5, 0.0}, 0.0, 0.1});
  s.bodies.push_back({1, cf::BodyKind::kRobot, {-1.0 + 0.1 * tick, 0.3}, {0.5, 0.0}, 0.0, 0.1});
  s.bodies.push_back({2, cf::BodyKind::kObstacle, {2.0, 0.0}, {-0.4, 0.0}, 3.14, 0.1});
  s.robots.push_back({0, reward, at_goal || end != cf::EpisodeEnd::kNone, collided, at_goal});
  s.robots.push_back({1, 0.0, false, false, false});
  return s;
}

int Neutral(const core::config::RunConfig& c) {
  return cf::ActionSet(c.scenario.actions).NeutralIndex();
}

core::learning::QPolicySnapshot Model(const core::config::RunConfig& c) {
  core::math::Rng init(3);
  const int obs = cf::ObservationSize(cf::MakeObservationConfig(c.learning));
  core::learning::QLearner learner(obs, cf::ActionSet(c.scenario.actions).Size(),
                                   cf::MakeQLearnerConfig(c.run.policy, c.learning),
                                   init);
  return learner.Latest();
}

TEST(LearnedPolicyTest, TurnsConsecutiveSnapshotsIntoTransitions) {
  const core::config::RunConfig c = TwoRobots();
  RobotAgent agent(c.scenario, 0, MakePolicy(c.run.policy, c), 1);
  LearnedPolicy& policy = *agent.Learned();
  // Without a model the correction is neutral and nothing is recorded.
  EXPECT_EQ(agent.Act(Snap(0, 0, 0.0, false, false), {}).action_index, Neutral(c));
  EXPECT_TRUE(policy.TakeExperience().empty());
  policy.Install(Model(c));
  const cf::Command c1 = agent.Act(Snap(0, 1, -0.01, false, false), {});
  EXPECT_EQ(c1.policy_version, 0u);
  agent.Act(Snap(0, 2, -0.01, false, false), {});
  std::vector<core::learning::Transition> t = policy.TakeExperience();
  ASSERT_EQ(t.size(), 1u);  // tick 1 -> 2
  EXPECT_EQ(t[0].action, c1.action_index);
  // Eq. 16 step reward minus the correction cost of the action taken.
  const double size = c1.action_index == Neutral(c) ? 0.0 : 1.0;
  EXPECT_GE(t[0].reward, -0.01 - 0.5 * size - 1e-12);
  EXPECT_LE(t[0].reward, -0.01 + 1e-12);
  EXPECT_FALSE(t[0].terminal);
  // A collision at the episode's final snapshot: terminal, with the training collision reward.
  agent.EndEpisode(Snap(0, 3, -0.25, true, false, cf::EpisodeEnd::kCollision));
  t = policy.TakeExperience();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_TRUE(t[0].terminal);
  EXPECT_LE(t[0].reward, -3.0);
  EXPECT_EQ(policy.Stats().transitions, 2u);
}

TEST(LearnedPolicyTest, SkippedTicksDropTheDecisionAndArrivalEndsRecording) {
  const core::config::RunConfig c = TwoRobots();
  RobotAgent agent(c.scenario, 0, MakePolicy(c.run.policy, c), 1);
  agent.Learned()->Install(Model(c));
  agent.Act(Snap(0, 0, 0.0, false, false), {});
  agent.Act(Snap(0, 2, -0.01, false, false), {});  // tick 1 never came
  EXPECT_TRUE(agent.Learned()->TakeExperience().empty());
  EXPECT_EQ(agent.Learned()->Stats().dropped_transitions, 1u);
  // Arriving at the goal is terminal; afterwards the robot holds the neutral correction.
  agent.Act(Snap(0, 3, 1.0, false, true), {});
  std::vector<core::learning::Transition> t = agent.Learned()->TakeExperience();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_TRUE(t[0].terminal);
  const cf::Command after = agent.Act(Snap(0, 4, 0.0, false, true), {});
  EXPECT_EQ(after.action_index, Neutral(c));
  EXPECT_TRUE(agent.Learned()->TakeExperience().empty());
}

TEST(LearnedPolicyTest, PosteriorUpdatesUseTheLearnersNStepTransitions) {
  // Episode 0 loses its final snapshot (its windows close at episode 1's first decision);
  // episode 1 ends in a collision. The outbox stays one-step; the actor absorbs the n-step
  // windows (learning.n_step = 3) a learner makes of that stream, so, with no model published in
  // between, its posteriors are that learner's refit on the same network.
  const core::config::RunConfig c = TwoRobots();
  ASSERT_EQ(c.learning.n_step, 3);
  RobotAgent agent(c.scenario, 0, MakePolicy(c.run.policy, c), 1);
  LearnedPolicy& policy = *agent.Learned();
  core::math::Rng init(3);  // Model()'s learner
  core::learning::QLearner learner(cf::ObservationSize(cf::MakeObservationConfig(c.learning)),
                                   cf::ActionSet(c.scenario.actions).Size(),
                                   cf::MakeQLearnerConfig(c.run.policy, c.learning), init);
  policy.Install(learner.Latest());
  core::learning::NStepAccumulator n_step(c.learning.n_step, c.learning.discount);
  std::vector<core::learning::Transition> ready;
  auto learn = [&](const std::vector<core::learning::Transition>& one_step) {
    for (const core::learning::Transition& t : one_step) n_step.Push(t, &ready);
    n_step.Flush(&ready);  // the batch flagged last_of_episode
  };
  for (int k = 0; k <= 4; ++k) agent.Act(Snap(0, k, -0.01, false, false), {});
  agent.Act(Snap(1, 0, 0.0, false, false), {});
  std::vector<core::learning::Transition> sent = policy.TakeExperience();
  EXPECT_EQ(sent.size(), 4u);
  learn(sent);
  for (int k = 1; k <= 3; ++k) agent.Act(Snap(1, k, -0.01, false, false), {});
  agent.EndEpisode(Snap(1, 4, -0.25, true, false, cf::EpisodeEnd::kCollision));
  sent = policy.TakeExperience();
  ASSERT_EQ(sent.size(), 4u);
  for (const core::learning::Transition& t : sent) EXPECT_EQ(t.steps, 1);
  learn(sent);
  ASSERT_EQ(ready.size(), 8u);
  EXPECT_EQ(ready[1].steps, 3);
  EXPECT_TRUE(ready.back().terminal);
  for (const core::learning::Transition& t : ready) learner.Add(t);
  EXPECT_EQ(policy.Actor().LocalUpdates(), 8);
  // To float precision: the refit runs the network on a batch of observations, the actor on one
  // at a time, and on this observation size Eigen's float matrix-matrix and matrix-vector
  // products round differently (about 1e-8 relative here; a one-step target is off by O(1)).
  // A resumed agent (learner::ActorUpdates): the same model installed afresh, then the same
  // windows absorbed, holds exactly the posteriors the playing agent built.
  LearnedPolicy resumed(c, c.run.policy, /*frozen=*/false);
  resumed.Install(learner.Latest());
  resumed.Absorb(ready);
  ASSERT_EQ(resumed.Actor().Posteriors().size(), policy.Actor().Posteriors().size());
  for (std::size_t a = 0; a < policy.Actor().Posteriors().size(); ++a) {
    const core::math::BayesLinRegState x = resumed.Actor().Posteriors()[a].State();
    const core::math::BayesLinRegState y = policy.Actor().Posteriors()[a].State();
    EXPECT_EQ(x.phi_y, y.phi_y) << "action " << a;
    EXPECT_EQ(x.precision_cholesky, y.precision_cholesky) << "action " << a;
    EXPECT_EQ(x.yy, y.yy) << "action " << a;
    EXPECT_EQ(x.count, y.count) << "action " << a;
  }
  core::learning::ExpectRankOneIsTheRefit(policy.Actor().Posteriors(), learner.Publish(), 1e-6);
}

TEST(LearnedPolicyTest, FrozenPolicyRecordsNothingAndRefusesAModelThatDoesNotFit) {
  core::config::RunConfig c = TwoRobots();
  RobotAgent agent(c.scenario, 0, MakePolicy(c.run.policy, c, /*frozen=*/true), 1);
  agent.Learned()->Install(Model(c));
  for (int k = 0; k < 4; ++k) agent.Act(Snap(0, k, -0.01, false, false), {});
  EXPECT_TRUE(agent.Learned()->TakeExperience().empty());
  core::config::RunConfig bigger = c;
  bigger.learning.observation_bodies = 3;
  EXPECT_THROW(agent.Learned()->Install(Model(bigger)), std::invalid_argument);
}

TEST(LearnedPolicyTest, ThreatGateLeavesSafeStepsToConsensusAndRecordsThem) {
  // Robot 0 at (-0.9, -0.3) driving +x at 0.5 m/s at tick 1, the obstacle at (2, 0) coming at
  // 0.4 m/s: 2.9 m apart along x, closing at 0.9 m/s. With a 3 s look-ahead it comes within
  // 0.16 m of clearance (a threat); with 1 s it is still 1.8 m away (none). Robot 1 keeps 0.4 m.
  core::config::RunConfig off = TwoRobots();
  core::config::RunConfig open = off;
  open.learning.threat_gate = {true, 3.0, 0.3, 0.0, false};
  core::config::RunConfig closed = off;
  closed.learning.threat_gate = {true, 1.0, 0.3, 0.0, false};
  std::vector<cf::Command> first;
  for (const core::config::RunConfig* c : {&off, &open, &closed}) {
    RobotAgent agent(c->scenario, 0, MakePolicy(c->run.policy, *c), 1);
    agent.Learned()->Install(Model(off));
    first.push_back(agent.Act(Snap(0, 1, -0.01, false, false), {}));
    agent.Act(Snap(0, 2, -0.01, false, false), {});
    const std::vector<core::learning::Transition> t = agent.Learned()->TakeExperience();
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].action, first.back().action_index);
    const LearnedPolicyStats& stats = agent.Learned()->Stats();
    EXPECT_EQ(stats.gate_closed, c == &closed ? 2u : 0u);
    EXPECT_EQ(stats.decisions, c == &closed ? 0u : 2u);
  }
  // Open: the model decides exactly as without the gate. Closed: the zero correction.
  EXPECT_EQ(first[1].action_index, first[0].action_index);
  EXPECT_EQ(first[2].action_index, Neutral(off));
  const core::control::UnicycleCommand zero =
      cf::ActionSet(off.scenario.actions).Correction(Neutral(off));
  EXPECT_EQ(zero.v_mps, 0.0);
  EXPECT_EQ(zero.dpsi_rad, 0.0);
  EXPECT_TRUE(std::isnan(first[2].zeta));
}

TEST(LearnedPolicyTest, SafetyShieldTakesOnlyActionsPredictedNotToCollide) {
  // Robot 0 heading +x, a 0.7 m margin (reach 0.9 m) and an unbounded horizon, in two scenes
  // taken in turn. Ahead: the obstacle stands 1 m ahead on the robot's line, so every command
  // that moves the robot passes within reach of it (the largest turn, 0.2 pi, leaves it
  // 1 m x sin(0.63) = 0.59 m off the path) and only stopping is safe. Behind: it comes from 1 m
  // behind at 0.45 m/s, so stopping or driving slower is caught and only full speed is safe.
  // No action is safe in both, so the model's choices cannot all be. Robot 1 is a formation of
  // its own, 5 m to the side, driving +x to its own goal (the shield predicts it at its
  // consensus command, core/formation/safety_shield.hpp). Frozen policies, one model: the
  // shielded one must take the unshielded one's choice whenever that is safe, and a safe action
  // otherwise.
  core::config::RunConfig off = TwoRobots();
  core::config::FormationConfig side = off.scenario.formations[0];
  side.start_m = {-1.0, 5.0};
  side.goal_m = {50.0, 5.0};
  side.robots = {side.robots[1]};
  side.robots[0].offset_m.setZero();
  off.scenario.formations[0].robots = {off.scenario.formations[0].robots[0]};
  off.scenario.formations.push_back(side);
  core::config::RunConfig on = off;
  on.learning.safety_shield = {true, 1e6, 0.7};
  auto scene = [](int tick) {
    cf::WorldSnapshot s = Snap(0, tick, -0.01, false, false);
    const bool ahead = tick % 2 == 1;
    s.bodies[1].p_m.y() = 5.0;
    s.bodies[2].p_m = s.bodies[0].p_m + Eigen::Vector2d(ahead ? 1.0 : -1.0, 0.0);
    s.bodies[2].v_mps = Eigen::Vector2d(ahead ? 0.0 : 0.45, 0.0);
    return s;
  };
  const cf::ScenarioLayout layout = cf::BuildLayout(on.scenario);
  const cf::ActionSet actions(on.scenario.actions);
  RobotAgent plain(off.scenario, 0, MakePolicy(off.run.policy, off, true), 1);
  RobotAgent shielded(on.scenario, 0, MakePolicy(on.run.policy, on, true), 1);
  plain.Learned()->Install(Model(off));
  shielded.Learned()->Install(Model(off));
  std::uint64_t unsafe_choices = 0;
  for (int tick = 1; tick <= 12; ++tick) {
    const cf::WorldSnapshot s = scene(tick);
    const cf::Command a = plain.Act(s, {});
    const cf::Command b = shielded.Act(s, {});
    const cf::BodyForecast forecast = cf::ForecastBodies(on.scenario, layout, s, 0, actions);
    auto collision_time = [&](const cf::Command& c) {
      return cf::PredictedCollisionTime(s, s.bodies[0], {c.speed_mps, c.heading_change_rad}, 0.7,
                                        forecast);
    };
    EXPECT_TRUE(std::isinf(collision_time(b))) << "tick " << tick;
    if (std::isinf(collision_time(a))) {
      EXPECT_EQ(b.action_index, a.action_index) << "tick " << tick;
    } else {
      ++unsafe_choices;
    }
  }
  EXPECT_GT(unsafe_choices, 0u);
  EXPECT_EQ(shielded.Learned()->Stats().shield_vetoes, unsafe_choices);
  EXPECT_EQ(plain.Learned()->Stats().shield_vetoes, 0u);
}

// Shielding with punishment (learning.veto_counterfactuals): a training policy records, for each
// action the shield vetoes, the one-step terminal transition (x, a_vetoed, collision_reward) at
// the observation of that decision, beside the transition of the action it took; without the
// option the same decisions are taken and nothing more is recorded. Scene: one robot with the
// obstacle standing 1 m ahead on its line and a 0.7 m margin, so every command that moves the
// robot is vetoed (SafetyShieldTakesOnlyActionsPredictedNotToCollide).
TEST(LearnedPolicyTest, AVetoedActionYieldsItsCounterfactualTransition) {
  core::config::RunConfig off = TwoRobots();
  off.scenario.formations[0].robots = {off.scenario.formations[0].robots[0]};
  off.learning.observation_bodies = 1;
  off.learning.safety_shield = {true, 1e6, 0.7};
  core::config::RunConfig on = off;
  on.learning.veto_counterfactuals = true;
  auto scene = [](int tick) {
    cf::WorldSnapshot s = Snap(0, tick, -0.01, false, false);
    s.bodies.erase(s.bodies.begin() + 1);  // robot 1 is not in this scenario
    s.bodies[1].id = 1;
    s.robots.pop_back();
    s.bodies[1].p_m = s.bodies[0].p_m + Eigen::Vector2d(1.0, 0.0);
    s.bodies[1].v_mps.setZero();
    return s;
  };
  RobotAgent plain(off.scenario, 0, MakePolicy(off.run.policy, off), 1);
  RobotAgent punished(on.scenario, 0, MakePolicy(on.run.policy, on), 1);
  plain.Learned()->Install(Model(off));
  punished.Learned()->Install(Model(on));
  std::vector<int> vetoed_ticks;
  for (int tick = 1; tick <= 12; ++tick) {
    const std::uint64_t before = punished.Learned()->Stats().shield_vetoes;
    const cf::Command a = plain.Act(scene(tick), {});
    const cf::Command b = punished.Act(scene(tick), {});
    EXPECT_EQ(a.action_index, b.action_index) << "tick " << tick;
    if (punished.Learned()->Stats().shield_vetoes > before) vetoed_ticks.push_back(tick);
  }
  punished.EndEpisode(scene(13));
  plain.EndEpisode(scene(13));
  // IDS explores with a random model: some of its 12 choices move the robot and are vetoed.
  ASSERT_FALSE(vetoed_ticks.empty());
  EXPECT_EQ(punished.Learned()->Stats().counterfactuals, vetoed_ticks.size());
  EXPECT_TRUE(plain.Learned()->TakeCounterfactuals().empty());
  EXPECT_EQ(plain.Learned()->Stats().counterfactuals, 0u);

  const std::vector<core::learning::Transition> taken = punished.Learned()->TakeExperience();
  const std::vector<core::learning::Transition> counterfactuals =
      punished.Learned()->TakeCounterfactuals();
  ASSERT_EQ(taken.size(), 12u);  // ticks 1-12, the last completed by the final snapshot
  ASSERT_EQ(counterfactuals.size(), vetoed_ticks.size());
  for (std::size_t k = 0; k < counterfactuals.size(); ++k) {
    const core::learning::Transition& cfx = counterfactuals[k];
    const core::learning::Transition& t = taken[static_cast<std::size_t>(vetoed_ticks[k] - 1)];
    EXPECT_EQ(cfx.obs, t.obs) << "veto " << k;
    EXPECT_NE(cfx.action, t.action) << "veto " << k;
    EXPECT_EQ(cfx.reward, on.learning.collision_reward);
    EXPECT_TRUE(cfx.terminal);
    EXPECT_EQ(cfx.steps, 1);
    EXPECT_EQ(cfx.next_obs.size(), cfx.obs.size());
    EXPECT_FALSE(t.terminal);  // the step actually taken goes on
  }
  EXPECT_TRUE(punished.Learned()->TakeCounterfactuals().empty());  // moved out
  // The option asks for the shield.
  core::config::RunConfig unshielded = on;
  unshielded.learning.safety_shield.enabled = false;
  EXPECT_FALSE(core::config::Validate(unshielded.learning).empty());
  EXPECT_TRUE(core::config::Validate(on.learning).empty());
}

// One robot with the obstacle standing 1 m ahead on its line and a 0.7 m shield margin, in
// episode `episode`: every command that moves the robot is vetoed (reach 0.9 m, so a command at
// speed v meets it at 0.1 m / v, within the 1e6 s horizon), stopping is not.
cf::WorldSnapshot ObstacleAhead(int episode, int tick) {
  cf::WorldSnapshot s = Snap(episode, tick, -0.01, false, false);
  s.bodies.erase(s.bodies.begin() + 1);  // robot 1 is not in this scenario
  s.bodies[1].id = 1;
  s.robots.pop_back();
  s.bodies[1].p_m = s.bodies[0].p_m + Eigen::Vector2d(1.0, 0.0);
  s.bodies[1].v_mps.setZero();
  return s;
}

core::config::RunConfig OneRobotShielded() {
  core::config::RunConfig c = TwoRobots();
  c.scenario.formations[0].robots = {c.scenario.formations[0].robots[0]};
  c.learning.observation_bodies = 1;
  c.learning.safety_shield = {true, 1e6, 0.7};
  return c;
}

// The shield anneal (learning.shield_anneal, core/formation/shield_anneal.hpp): a training
// policy applies the shield in an episode the anneal keeps it for and not in one past
// to_episode, where it acts exactly as an unshielded policy; a frozen policy ignores the anneal.
TEST(LearnedPolicyTest, TheShieldAnnealTurnsTheShieldOffInLateTrainingEpisodesOnly) {
  const core::config::RunConfig shielded = OneRobotShielded();
  core::config::RunConfig annealed = shielded;
  annealed.learning.shield_anneal = {true, 2, 3};  // episodes <= 2 shielded, >= 3 not
  core::config::RunConfig unshielded = shielded;
  unshielded.learning.safety_shield.enabled = false;
  auto play = [](const core::config::RunConfig& c, bool frozen, int episode,
                 std::vector<int>* actions) {
    RobotAgent agent(c.scenario, 0, MakePolicy(c.run.policy, c, frozen), 1);
    agent.Learned()->Install(Model(c));
    for (int tick = 1; tick <= 12; ++tick) {
      actions->push_back(agent.Act(ObstacleAhead(episode, tick), {}).action_index);
    }
    return agent.Learned()->Stats().shield_vetoes;
  };
  std::vector<int> a, b;
  // Episode 1: the anneal keeps the shield, the same decisions and vetoes as without an anneal.
  const std::uint64_t early_vetoes = play(annealed, false, 1, &a);
  EXPECT_EQ(play(shielded, false, 1, &b), early_vetoes);
  EXPECT_EQ(a, b);
  EXPECT_GT(early_vetoes, 0u);  // IDS explores with a random model: some choices move, vetoed
  // Episode 5: no shield, the unshielded policy's decisions, some of them moving ones.
  a.clear();
  b.clear();
  EXPECT_EQ(play(annealed, false, 5, &a), 0u);
  play(unshielded, false, 5, &b);
  EXPECT_EQ(a, b);
  b.clear();
  EXPECT_GT(play(shielded, false, 5, &b), 0u);  // the same episode shielded: vetoes
  EXPECT_NE(a, b);
  // Frozen: the anneal changes nothing, whatever the episode.
  a.clear();
  b.clear();
  EXPECT_EQ(play(annealed, true, 5, &a), play(shielded, true, 5, &b));
  EXPECT_EQ(a, b);
}

// learning.veto_counterfactual_within_s: only a veto whose predicted contact comes within it
// yields a counterfactual. In ObstacleAhead the vetoed commands meet the obstacle at
// 0.1 m / v >= 0.2 s (v <= v_max 0.5 m/s): a cutoff of 0.1 s keeps none, the default all.
TEST(LearnedPolicyTest, CounterfactualsOnlyForContactsWithinTheCutoff) {
  core::config::RunConfig every = OneRobotShielded();
  every.learning.veto_counterfactuals = true;
  core::config::RunConfig soon = every;
  soon.learning.veto_counterfactual_within_s = 0.1;
  RobotAgent a(every.scenario, 0, MakePolicy(every.run.policy, every), 1);
  RobotAgent b(soon.scenario, 0, MakePolicy(soon.run.policy, soon), 1);
  a.Learned()->Install(Model(every));
  b.Learned()->Install(Model(soon));
  for (int tick = 1; tick <= 12; ++tick) {
    EXPECT_EQ(a.Act(ObstacleAhead(0, tick), {}).action_index,
              b.Act(ObstacleAhead(0, tick), {}).action_index);
  }
  ASSERT_GT(a.Learned()->Stats().shield_vetoes, 0u);
  EXPECT_EQ(b.Learned()->Stats().shield_vetoes, a.Learned()->Stats().shield_vetoes);
  EXPECT_EQ(a.Learned()->Stats().counterfactuals, a.Learned()->Stats().shield_vetoes);
  EXPECT_EQ(b.Learned()->Stats().counterfactuals, 0u);
  EXPECT_TRUE(b.Learned()->TakeCounterfactuals().empty());
}

// The epistemic gate: a frozen policy whose zeta is above the threshold hands the tick over to
// its fallback (ORCA: action -1 and ORCA's correction; lookahead: action -1 and the planner's
// command; conservative: the shield's most conservative action) and says so; below it the
// policy's own action stands; a training policy ignores the gate.
TEST(LearnedPolicyTest, EpistemicGateHandsOverAboveTheThreshold) {
  core::config::RunConfig c = TwoRobots();
  // The obstacle in robot 0's lane, 0.9 m ahead and closing: the consensus command would meet it,
  // so each fallback has something to do.
  cf::WorldSnapshot snap = Snap(0, 1, -0.01, false, false);
  snap.bodies[2].p_m = {0.0, -0.3};
  auto act = [&](const core::config::RunConfig& config, bool frozen) {
    RobotAgent agent(config.scenario, 0, MakePolicy(config.run.policy, config, frozen), 1);
    agent.Learned()->Install(Model(config));
    return std::make_pair(agent.Act(snap, {}), agent.Learned()->Stats().epistemic_handovers);
  };
  const auto [ungated, none] = act(c, true);
  EXPECT_EQ(ungated.epistemic_gate, -1);
  ASSERT_FALSE(std::isnan(ungated.zeta));
  ASSERT_GT(ungated.zeta, 0.0);

  c.learning.epistemic_gate.enabled = true;
  c.learning.epistemic_gate.zeta_threshold = 1e6;  // above any zeta: open
  const auto [open, open_handovers] = act(c, true);
  EXPECT_EQ(open.epistemic_gate, 0);
  EXPECT_EQ(open.action_index, ungated.action_index);
  EXPECT_EQ(open_handovers, 0u);

  c.learning.epistemic_gate.zeta_threshold = 0.0;  // below any zeta: closed
  c.learning.epistemic_gate.fallback = core::config::EpistemicFallback::kOrca;
  const auto [orca, orca_handovers] = act(c, true);
  EXPECT_EQ(orca.epistemic_gate, 1);
  EXPECT_EQ(orca.action_index, -1);
  EXPECT_EQ(orca.zeta, ungated.zeta);  // the zeta that closed the gate
  EXPECT_EQ(orca_handovers, 1u);
  RobotAgent orca_agent(c.scenario, 0, MakePolicy(core::config::PolicyKind::kOrca, c), 1);
  const cf::Command reference = orca_agent.Act(snap, {});
  EXPECT_EQ(orca.speed_mps, reference.speed_mps);
  EXPECT_EQ(orca.heading_change_rad, reference.heading_change_rad);

  const cf::ScenarioLayout layout = cf::BuildLayout(c.scenario);
  const cf::ActionSet actions(c.scenario.actions);
  const cf::BodyForecast forecast = cf::ForecastBodies(c.scenario, layout, snap, 0, actions);
  RobotAgent probe(c.scenario, 0, MakePolicy(core::config::PolicyKind::kConsensus, c), 1);
  const cf::Command u = probe.Act(snap, {});  // the consensus command itself

  c.learning.epistemic_gate.fallback = core::config::EpistemicFallback::kLookahead;
  const auto [lookahead, lookahead_handovers] = act(c, true);
  EXPECT_EQ(lookahead.epistemic_gate, 1);
  EXPECT_EQ(lookahead.action_index, -1);
  EXPECT_EQ(lookahead_handovers, 1u);
  // The Eq. 13 velocity the agent acted on: no neighbour states were given, goal attraction only.
  const Eigen::Vector2d v_des = core::control::FormationVelocity(
      c.scenario.consensus, snap.bodies[0].p_m, layout.robots[0].goal_m, {});
  const core::control::UnicycleCommand planned =
      cf::PlanLookahead(c.scenario, snap, 0, layout.robots[0].goal_m, v_des,
                        {u.speed_mps, u.heading_change_rad}, forecast)
          .command;
  EXPECT_NEAR(lookahead.speed_mps, planned.v_mps, 1e-12);
  EXPECT_NEAR(lookahead.heading_change_rad, planned.dpsi_rad, 1e-12);
  // It is the planner's own answer: neither the consensus command nor ORCA's.
  EXPECT_FALSE(lookahead.speed_mps == u.speed_mps &&
               lookahead.heading_change_rad == u.heading_change_rad);
  EXPECT_FALSE(lookahead.speed_mps == reference.speed_mps &&
               lookahead.heading_change_rad == reference.heading_change_rad);

  c.learning.epistemic_gate.fallback = core::config::EpistemicFallback::kConservative;
  const auto [conservative, conservative_handovers] = act(c, true);
  EXPECT_EQ(conservative.epistemic_gate, 1);
  EXPECT_EQ(conservative_handovers, 1u);
  EXPECT_EQ(conservative.action_index,
            cf::ConservativeAction(c.learning.safety_shield, snap, 0, c.scenario.unicycle,
                                   {u.speed_mps, u.heading_change_rad}, actions, &forecast));

  const auto [training, training_handovers] = act(c, false);
  EXPECT_EQ(training.epistemic_gate, -1);
  EXPECT_EQ(training_handovers, 0u);
}

TEST(LearnedPolicyTest, ThreatGateNeedsTheZeroCorrection) {
  auto gate_issues = [](const core::config::RunConfig& c) {
    int n = 0;
    for (const core::config::ConfigIssue& i : core::config::Validate(c)) {
      n += i.field == "learning.threat_gate.enabled";
    }
    return n;
  };
  core::config::RunConfig c = TwoRobots();
  c.learning.threat_gate.enabled = true;
  EXPECT_EQ(gate_issues(c), 0);
  c.scenario.actions.speed_deltas_mps = {-0.25, 0.25};  // no dv = 0
  EXPECT_EQ(gate_issues(c), 1);
  c.learning.threat_gate.enabled = false;
  EXPECT_EQ(gate_issues(c), 0);
}

TEST(ExperienceOutboxTest, NumbersBatchesAndFlagsTheLastOnePerEpisode) {
  ExperienceOutbox outbox(3, 2, 9);
  std::vector<core::learning::Transition> five(5);
  for (auto& t : five) {
    t.obs = Eigen::VectorXf::Zero(1);
    t.next_obs = Eigen::VectorXf::Zero(1);
  }
  outbox.Add(0, 4, five);
  EXPECT_EQ(outbox.Ready(), 2u);  // two full batches; one transition waits
  outbox.CloseEpisode(0, 4);
  ASSERT_EQ(outbox.Ready(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(outbox.Front().sequence, k);
    EXPECT_EQ(outbox.Front().episode, 0);
    EXPECT_EQ(outbox.Front().robot_id, 3);
    EXPECT_EQ(outbox.Front().source, 9u);
    EXPECT_EQ(outbox.Front().last_of_episode, k == 2);
    outbox.Pop();
  }
  // A new episode closes an open one with an empty last batch.
  outbox.Add(1, 5, {});
  outbox.Add(2, 5, {});
  ASSERT_EQ(outbox.Ready(), 1u);
  EXPECT_EQ(outbox.Front().episode, 1);
  EXPECT_TRUE(outbox.Front().last_of_episode);
  EXPECT_TRUE(outbox.Front().transitions.empty());
  EXPECT_THROW(ExperienceOutbox(0, 0), std::invalid_argument);
}

// Counterfactuals ride in the episode's batches beside its transitions, at most batch_size of
// each per batch, and the last batch comes only once both are out.
TEST(ExperienceOutboxTest, CounterfactualsRideInTheEpisodesBatches) {
  ExperienceOutbox outbox(1, 2);
  auto some = [](int n, float value) {
    std::vector<core::learning::Transition> v(static_cast<std::size_t>(n));
    for (auto& t : v) {
      t.obs = Eigen::VectorXf::Constant(1, value);
      t.next_obs = t.obs;
    }
    return v;
  };
  outbox.Add(0, 1, some(1, 0.0f), some(5, 1.0f));
  outbox.CloseEpisode(0, 1);
  std::vector<std::size_t> transitions;
  std::vector<std::size_t> counterfactuals;
  for (; !outbox.Empty(); outbox.Pop()) {
    transitions.push_back(outbox.Front().transitions.size());
    counterfactuals.push_back(outbox.Front().counterfactuals.size());
    EXPECT_EQ(outbox.Front().last_of_episode, outbox.Ready() == 1);
    for (const auto& t : outbox.Front().counterfactuals) EXPECT_EQ(t.obs[0], 1.0f);
  }
  EXPECT_EQ(transitions, (std::vector<std::size_t>{1, 0, 0}));
  EXPECT_EQ(counterfactuals, (std::vector<std::size_t>{2, 2, 1}));
}

TEST(PolicyTest, OrcaIsAPolicyVariant) {
  core::config::RunConfig c = TwoRobots();
  EXPECT_TRUE(std::holds_alternative<OrcaPolicy>(MakePolicy(core::config::PolicyKind::kOrca, c)));
}

}  // namespace
}  // namespace swarm::robot_agent
