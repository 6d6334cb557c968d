// The holonomic ORCA simulator on the behaviours ORCA is known for (head-on passing, the symmetric
// circle's deadlock and its perturbation, overlaps of plain ORCA in crowds) and on what kSafe adds
// (no overlap at all), plus determinism.
#include "core/control/orca_sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/control/orca_scenario.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::control {
namespace {

OrcaScenario HeadOn(OrcaVariant variant) {
  OrcaScenario s;
  s.config.variant = variant;
  s.config.safety.radius_margin_m = 0.1;
  s.agents = {{{-10.0, 0.0}, {0.0, 0.0}, 0.5, true}, {{10.0, 0.0}, {0.0, 0.0}, 0.5, true}};
  s.goals_m = {{10.0, 0.0}, {-10.0, 0.0}};
  return s;
}

TEST(OrcaSimTest, TwoAgentsHeadOnPassWithoutTouching) {
  for (const OrcaVariant variant : {OrcaVariant::kPlain, OrcaVariant::kSafe}) {
    OrcaRunOptions options;
    options.perturb_mps = 0.0;  // exactly symmetric: both choose the same side of each other
    options.max_steps = 400;
    const OrcaRunResult r = RunOrcaScenario(HeadOn(variant), options);
    EXPECT_TRUE(r.finished);
    EXPECT_LT(r.steps, 120);  // 20 m at 1 m/s is 80 steps
    EXPECT_GT(r.min_clearance_m, 0.0);
    EXPECT_EQ(r.overlap_pair_steps, 0);
  }
}

// Perfect symmetry jams the circle: the discs meet in a ring that presses inwards everywhere.
// A perturbation of 1 % of the preferred speed breaks it. (With RVO2's 1e-4 the 8-disc ring of
// this test still turns too slowly to open within the time limit.)
TEST(OrcaSimTest, SymmetricCircleDeadlocksAndAPerturbationFreesIt) {
  const OrcaScenario circle = MakeCircleScenario(8, 20.0);
  OrcaRunOptions options;
  options.max_steps = 3000;
  options.perturb_mps = 0.0;
  const OrcaRunResult symmetric = RunOrcaScenario(circle, options);
  EXPECT_FALSE(symmetric.finished);
  options.perturb_mps = 0.01;
  const OrcaRunResult perturbed = RunOrcaScenario(circle, options);
  EXPECT_TRUE(perturbed.finished);
  EXPECT_LT(perturbed.steps, 2000);
  // Where they got to: the jammed ring has nobody at the goal and, over the last
  // kProgressWindowSteps steps, came closer by less than a hair (the ring settles in the first
  // hundred steps: 40 m at 1 m/s is 160 steps); the finished run has everybody there.
  EXPECT_EQ(symmetric.agents_at_goal, 0);
  EXPECT_EQ(symmetric.progress_window_steps, kProgressWindowSteps);
  EXPECT_LT(std::abs(symmetric.recent_progress_m), 1e-3);
  EXPECT_GT(symmetric.mean_goal_distance_m, 10.0);  // the ring lies around the centre, 20 m out
  EXPECT_EQ(perturbed.agents_at_goal, 8);
  EXPECT_LT(perturbed.mean_goal_distance_m, 1.5);   // every disc within its radius
  EXPECT_EQ(perturbed.progress_window_steps, perturbed.steps / 2);
}

TEST(OrcaSimTest, PerturbedEightAgentCircleHasNoOverlap) {
  for (const OrcaVariant variant : {OrcaVariant::kPlain, OrcaVariant::kSafe}) {
    OrcaScenario circle = MakeCircleScenario(8, 200.0);
    circle.config.variant = variant;
    OrcaRunOptions options;
    options.perturb_mps = 0.01;
    const OrcaRunResult r = RunOrcaScenario(circle, options);
    EXPECT_TRUE(r.finished);
    // Plain ORCA can end a step exactly touching (a rounding hair below R); kSafe keeps its margin.
    EXPECT_GT(r.min_clearance_m, variant == OrcaVariant::kSafe ? 1e-3 - 1e-12 : -1e-9);
    if (variant == OrcaVariant::kSafe) {
      EXPECT_EQ(r.overlap_pair_steps, 0);
    }
  }
}

// The crowd of RVO2's Circle benchmark: plain ORCA's §4.4 fallback lets discs overlap; kSafe
// finishes without a single overlapping pair.
TEST(OrcaSimTest, DenseCircleOverlapsInPlainOrcaButNotInTheSafeVariant) {
  OrcaScenario circle = MakeCircleScenario(100, 200.0);
  const OrcaRunOptions options;
  circle.config.variant = OrcaVariant::kPlain;
  const OrcaRunResult plain = RunOrcaScenario(circle, options);
  EXPECT_TRUE(plain.finished);
  EXPECT_GT(plain.overlap_pair_steps, 100);
  EXPECT_GT(plain.soft_relaxed, 0);
  circle.config.variant = OrcaVariant::kSafe;
  const OrcaRunResult safe = RunOrcaScenario(circle, options);
  EXPECT_TRUE(safe.finished);
  EXPECT_EQ(safe.overlap_pair_steps, 0);
  EXPECT_GE(safe.min_clearance_m, 1e-3 - 1e-12);
  EXPECT_EQ(safe.all_relaxed, 0);  // the hard guards were always feasible
  EXPECT_LE(safe.steps, plain.steps * 11 / 10);
}

std::uint64_t TrajectoryHash(const OrcaScenario& scenario, const OrcaRunOptions& options) {
  std::uint64_t h = 0;
  RunOrcaScenario(scenario, options, [&](int, std::span<const OrcaBody> agents) {
    for (const OrcaBody& a : agents) {
      for (const double x : {a.p_m.x(), a.p_m.y(), a.v_mps.x(), a.v_mps.y()}) {
        h = math::SplitMix64(h ^ std::bit_cast<std::uint64_t>(x));
      }
    }
  });
  return h;
}

TEST(OrcaSimTest, SameSeedSameTrajectory) {
  const OrcaScenario circle = MakeCircleScenario(20, 30.0);
  OrcaRunOptions options;
  options.max_steps = 300;
  options.perturb_mps = 0.01;
  options.seed = 4;
  const std::uint64_t first = TrajectoryHash(circle, options);
  EXPECT_EQ(TrajectoryHash(circle, options), first);
  options.seed = 5;
  EXPECT_NE(TrajectoryHash(circle, options), first);
}

TEST(OrcaSimTest, AgentDodgesANonReactiveObstacle) {
  // An agent holding its place and a body driving straight through it that does not react.
  OrcaConfig config;
  config.time_step_s = 0.1;
  config.max_speed_mps = 1.0;
  config.time_horizon_s = 3.0;
  config.safety.radius_margin_m = 0.05;
  OrcaSimulator sim(config,
                    {{{0.0, 0.0}, {0.0, 0.0}, 0.5, true}, {{6.0, 0.05}, {-0.8, 0.0}, 0.5, false}});
  double min_clearance = 1e9;
  for (int k = 0; k < 150; ++k) {
    const Eigen::Vector2d hold = -sim.Agents()[0].p_m;  // back towards the origin
    const std::vector<Eigen::Vector2d> v_pref = {hold, {-0.8, 0.0}};
    sim.Step(v_pref);
    min_clearance = std::min(min_clearance, MeasurePairs(sim.Agents()).min_clearance_m);
  }
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_LT(sim.Agents()[1].p_m.x(), -5.0);  // the obstacle went straight through
  EXPECT_NEAR(sim.Agents()[1].p_m.y(), 0.05, 1e-12);
}

TEST(OrcaSimTest, BadInputIsRejected) {
  EXPECT_THROW(OrcaSimulator(OrcaConfig{}, {{{0.0, 0.0}, {0.0, 0.0}, 0.0, true}}),
               std::invalid_argument);
  OrcaSimulator sim(OrcaConfig{}, {{{0.0, 0.0}, {0.0, 0.0}, 1.0, true}});
  EXPECT_THROW(sim.Step(std::vector<Eigen::Vector2d>{}), std::invalid_argument);
  EXPECT_THROW(sim.Step(std::vector<Eigen::Vector2d>{{std::nan(""), 0.0}}), std::invalid_argument);
  EXPECT_THROW(MakeCircleScenario(0, 10.0), std::invalid_argument);
  OrcaRunOptions options;
  options.perturb_mps = -1.0;
  EXPECT_THROW(RunOrcaScenario(MakeCircleScenario(2, 10.0), options), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::control
