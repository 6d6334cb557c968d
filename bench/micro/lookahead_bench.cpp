// Micro-benchmark of the epistemic gate's lookahead fallback (core/formation/lookahead_planner.hpp)
// at the sizes of unseen/dense_crossing: 4 formation robots in a 0.6 m square and 12 obstacles,
// horizon 3 s (15 ticks), 24 headings x 5 speeds x 3 legs. Case `free`: nothing is in the way of
// the consensus manoeuvre, one rollout; case `blocked`: an obstacle comes head-on, so every
// candidate is rolled out (the worst case). Compare with BM_SafetyShield (shield_bench.cpp) and
// BM_MdpDecision (mdp_bench.cpp), the decisions it replaces when the gate closes.

#include <benchmark/benchmark.h>

#include "core/config/scenario_config.hpp"
#include "core/formation/lookahead_planner.hpp"

namespace swarm::core::formation {
namespace {

WorldSnapshot Scene(bool blocked) {
  WorldSnapshot s;
  const double offsets[4][2] = {{0.3, 0.3}, {0.3, -0.3}, {-0.3, 0.3}, {-0.3, -0.3}};
  for (int i = 0; i < 4; ++i) {
    s.bodies.push_back({i, BodyKind::kRobot, {offsets[i][0], offsets[i][1]}, {0.5, 0.0}, 0.0, 0.1});
  }
  // Obstacle 4 comes at robot 0 head-on from 1.5 m, or passes far away.
  const Eigen::Vector2d p4 = blocked ? Eigen::Vector2d(1.8, 0.3) : Eigen::Vector2d(4.0, 4.0);
  s.bodies.push_back({4, BodyKind::kObstacle, p4, {-0.4, 0.0}, 3.14, 0.1});
  // Eleven more crossing the arena 2-4 m away.
  for (int k = 5; k < 16; ++k) {
    const double y = -2.5 + 0.5 * (k - 5);
    s.bodies.push_back({k, BodyKind::kObstacle, {3.0 + 0.1 * k, y}, {-0.3, 0.1}, 3.0, 0.1});
  }
  return s;
}

void BM_LookaheadPlan(benchmark::State& state) {
  const bool blocked = state.range(0) == 1;
  const WorldSnapshot s = Scene(blocked);
  config::ScenarioConfig scenario;
  BodyForecast forecast;
  forecast.tick_s = scenario.dt_s;
  for (const BodyState& b : s.bodies) forecast.v_mps.push_back(b.v_mps);
  forecast.tick_v_mps.resize(s.bodies.size());
  const control::UnicycleCommand consensus{0.5, 0.0};
  for (auto _ : state) {
    const LookaheadPlan plan =
        PlanLookahead(scenario, s, 0, {4.5, 0.3}, {0.5, 0.0}, consensus, forecast);
    benchmark::DoNotOptimize(plan);
    const bool kept = plan.command.v_mps == consensus.v_mps && plan.command.dpsi_rad == 0.0;
    if (kept == blocked) state.SkipWithError("the scene does not give the intended case");
  }
}
BENCHMARK(BM_LookaheadPlan)->ArgName("blocked")->Arg(0)->Arg(1);

}  // namespace
}  // namespace swarm::core::formation
