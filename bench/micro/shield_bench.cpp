// Micro-benchmark of the learned policy's safety shield (core/formation/safety_shield.hpp) at the
// formation task's sizes: 8 bodies (4 formation robots in a 0.6 m square, 4 obstacles), the 20
// corrections of the action set, horizon 1 s, margin 0. Case `kept`: the model's choice is
// predicted safe, one prediction; case `vetoed`: it is predicted to collide, so every action is
// predicted (the worst case). Compare with BM_MdpDecision (mdp_bench.cpp), the decision the shield
// follows.

#include <benchmark/benchmark.h>

#include "core/config/scenario_config.hpp"
#include "core/formation/action_set.hpp"
#include "core/formation/safety_shield.hpp"

namespace swarm::core::formation {
namespace {

WorldSnapshot Scene(bool obstacle_ahead) {
  WorldSnapshot s;
  const double offsets[4][2] = {{0.3, 0.3}, {0.3, -0.3}, {-0.3, 0.3}, {-0.3, -0.3}};
  for (int i = 0; i < 4; ++i) {
    s.bodies.push_back({i, BodyKind::kRobot, {offsets[i][0], offsets[i][1]}, {0.5, 0.0}, 0.0, 0.1});
  }
  // Obstacle 4 stands 0.5 m ahead of robot 0 (its straight command collides) or far away.
  const Eigen::Vector2d near = obstacle_ahead ? Eigen::Vector2d(0.8, 0.3) : Eigen::Vector2d(4, 4);
  s.bodies.push_back({4, BodyKind::kObstacle, near, {0.0, 0.0}, 0.0, 0.1});
  for (int k = 5; k < 8; ++k) {
    s.bodies.push_back({k, BodyKind::kObstacle, {3.0, -1.0 + 0.5 * k}, {-0.4, 0.0}, 3.14, 0.1});
  }
  return s;
}

void BM_SafetyShield(benchmark::State& state) {
  const bool veto = state.range(0) == 1;
  const WorldSnapshot s = Scene(veto);
  const ActionSet actions{config::ActionSetConfig{}};
  const Eigen::VectorXd values = Eigen::VectorXd::LinSpaced(actions.Size(), -1.0, 0.0);
  const config::SafetyShieldConfig shield{true, 1.0, 0.0};
  const control::UnicycleLimits limits;
  const int straight = actions.NeutralIndex();
  for (auto _ : state) {
    const ShieldChoice c =
        ShieldAction(shield, s, 0, limits, {0.5, 0.0}, actions, values, straight);
    benchmark::DoNotOptimize(c);
    if (c.vetoed != veto) state.SkipWithError("the scene does not give the intended case");
  }
}
BENCHMARK(BM_SafetyShield)->ArgName("vetoed")->Arg(0)->Arg(1);

}  // namespace
}  // namespace swarm::core::formation
