#include "bench/bnl_bench/control_run.hpp"

#include <chrono>
#include <limits>
#include <stdexcept>

#include "core/envs/continuous_env.hpp"
#include "core/math/rng.hpp"

namespace swarm::bench {
namespace {

namespace envs = core::envs;
namespace learning = core::learning;
using Clock = std::chrono::steady_clock;

// Stream ids under the run's master seed.
enum Stream : std::uint64_t { kInit = 1, kActions = 2, kLearn = 3, kResets = 4, kEval = 6 };

envs::ContinuousEnv MakeEnv(const std::string& name) {
  std::optional<envs::ContinuousEnv> env = envs::MakeContinuousEnv(name);
  if (!env) {
    throw std::invalid_argument("unknown env '" + name + "' (expected one of " +
                                std::string(envs::ContinuousEnvNames()) + ")");
  }
  return *env;
}

double Evaluate(learning::DdpgAgent& agent, const std::string& env_name, int episodes,
                std::uint64_t seed) {
  envs::ContinuousEnv env = MakeEnv(env_name);
  return MeanEpisodeReturn(
      env, [&](const Eigen::VectorXf& obs) { return agent.Greedy(obs); }, episodes, seed, kEval);
}

}  // namespace

ControlRun RunControl(const learning::DdpgConfig& config, const ControlRunSettings& settings,
                      std::uint64_t seed, std::atomic<std::uint64_t>* progress) {
  envs::ContinuousEnv env = MakeEnv(settings.env);
  core::math::Rng init_rng = core::math::MakeRng(seed, {kInit});
  core::math::Rng action_rng = core::math::MakeRng(seed, {kActions});
  core::math::Rng learn_rng = core::math::MakeRng(seed, {kLearn});
  core::math::Rng reset_rng = core::math::MakeRng(seed, {kResets});
  learning::DdpgAgent agent(envs::ObsDim(env), envs::ActionDim(env), envs::ActionLow(env),
                            envs::ActionHigh(env), config, init_rng);
  ControlRun run;
  run.seed = seed;
  double train_seconds = 0.0;
  double episode_return = 0.0;
  double ended_returns = 0.0;  // of the training episodes ended since the last point
  int ended = 0;
  auto started = Clock::now();
  Eigen::VectorXf obs = envs::Reset(env, reset_rng);
  for (int step = 1; step <= settings.steps; ++step) {
    const Eigen::VectorXd action = agent.Act(obs, action_rng);
    const envs::EnvStep s = envs::Step(env, action);
    agent.Observe(obs, action, s.reward, s.observation, s.terminated, learn_rng);
    episode_return += s.reward;
    if (s.terminated || s.truncated) {
      ++run.training_episodes;
      ended_returns += episode_return;
      ++ended;
      episode_return = 0.0;
      obs = envs::Reset(env, reset_rng);
    } else {
      obs = s.observation;
    }
    if (progress != nullptr) progress->fetch_add(1, std::memory_order_relaxed);
    if (step % settings.eval_interval == 0 || step == settings.steps) {
      train_seconds += std::chrono::duration<double>(Clock::now() - started).count();
      run.evals.push_back(
          {step, train_seconds, Evaluate(agent, settings.env, settings.eval_episodes, seed)});
      run.training.push_back({step, train_seconds,
                              ended > 0 ? ended_returns / ended
                                        : std::numeric_limits<double>::quiet_NaN()});
      ended_returns = 0.0;
      ended = 0;
      started = Clock::now();
    }
  }
  run.train_seconds = train_seconds;
  run.nonfinite_steps = agent.NonfiniteSteps();
  run.posterior_refits = agent.Refits();
  return run;
}

}  // namespace swarm::bench
