#include "bench/bnl_bench/bandit_run.hpp"

#include <chrono>

#include "core/math/rng.hpp"

namespace swarm::bench {
namespace {

// Stream ids under the run's master seed.
enum Stream : std::uint64_t { kAgentInit = 1, kAgent = 2, kContext = 3, kReward = 4 };

}  // namespace

BanditRun RunBandit(const core::envs::MushroomBandit& env,
                    core::learning::BanditAlgorithm algorithm,
                    const core::learning::BanditAgentConfig& config, int steps, std::uint64_t seed,
                    std::atomic<std::uint64_t>* progress) {
  namespace envs = core::envs;
  BanditRun run;
  run.seed = seed;
  run.cumulative_pseudo_regret.resize(static_cast<std::size_t>(steps));
  run.cumulative_realised_regret.resize(static_cast<std::size_t>(steps));
  const auto start = std::chrono::steady_clock::now();

  core::math::Rng init_rng = core::math::MakeRng(seed, {kAgentInit});
  core::math::Rng agent_rng = core::math::MakeRng(seed, {kAgent});
  core::math::Rng context_rng = core::math::MakeRng(seed, {kContext});
  core::math::Rng reward_rng = core::math::MakeRng(seed, {kReward});
  core::learning::BanditAgent agent(algorithm, env.Dims(), envs::kMushroomActions, config, init_rng,
                                    steps);
  Eigen::VectorXf x(env.Dims());
  double pseudo = 0.0;
  double realised = 0.0;
  int eats_last_quarter = 0;
  const int quarter_start = steps - steps / 4;
  for (int t = 0; t < steps; ++t) {
    const int i = env.SampleContext(context_rng);
    x = env.Context(i).transpose();
    // Both actions' rewards are drawn every step, whatever the agent does, so the reward
    // stream is the same for every algorithm.
    const double reward_no_eat = env.SampleReward(i, envs::kNoEat, reward_rng);
    const double reward_eat = env.SampleReward(i, envs::kEat, reward_rng);
    const int action = agent.Act(x, agent_rng);
    const double reward = action == envs::kEat ? reward_eat : reward_no_eat;
    const double oracle_reward = env.OracleAction(i) == envs::kEat ? reward_eat : reward_no_eat;
    agent.Observe(x, action, reward, agent_rng);
    pseudo += env.PseudoRegret(i, action);
    realised += oracle_reward - reward;
    run.cumulative_pseudo_regret[static_cast<std::size_t>(t)] = pseudo;
    run.cumulative_realised_regret[static_cast<std::size_t>(t)] = realised;
    if (t >= quarter_start && action == envs::kEat) ++eats_last_quarter;
    if (progress != nullptr) progress->fetch_add(1, std::memory_order_relaxed);
  }
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.diagnostics = agent.Diagnostics();
  run.eat_rate_last_quarter = steps - quarter_start > 0
                                  ? static_cast<double>(eats_last_quarter) / (steps - quarter_start)
                                  : 0.0;
  const bool stopped_eating = run.eat_rate_last_quarter < 0.1;
  const bool units_dead = run.diagnostics.feature_units > 0 &&
                          2 * run.diagnostics.dead_units > run.diagnostics.feature_units;
  run.collapsed = stopped_eating || units_dead;
  return run;
}

}  // namespace swarm::bench
