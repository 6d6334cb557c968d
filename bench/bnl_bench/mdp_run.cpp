#include "bench/bnl_bench/mdp_run.hpp"

#include <time.h>

#include <chrono>
#include <limits>
#include <stdexcept>
#include <variant>

#include "core/envs/discrete_env.hpp"
#include "core/envs/reward_noise.hpp"
#include "core/learning/q_actor.hpp"
#include "core/math/rng.hpp"

namespace swarm::bench {
namespace {

namespace envs = core::envs;
namespace learning = core::learning;
using Clock = std::chrono::steady_clock;

// CPU seconds the calling thread has used (CLOCK_THREAD_CPUTIME_ID).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Stream ids under the run's master seed.
enum Stream : std::uint64_t {
  kInit = 1,
  kActions = 2,
  kMinibatch = 3,
  kResets = 4,
  kNoise = 5,
  kEval = 6
};

envs::DiscreteEnv MakeEnv(const std::string& name) {
  std::optional<envs::DiscreteEnv> env = envs::MakeDiscreteEnv(name);
  if (!env) {
    throw std::invalid_argument("unknown env '" + name + "' (expected one of " +
                                std::string(envs::DiscreteEnvNames()) + ")");
  }
  return *env;
}

// Mean return of `episodes` greedy episodes of the policy `act` (observation -> action), from the
// evaluation stream kEval (eval_curve.hpp).
template <typename Policy>
double EvaluatePolicy(Policy&& act, const std::string& env_name, int episodes,
                      std::uint64_t seed) {
  envs::DiscreteEnv env = MakeEnv(env_name);
  return MeanEpisodeReturn(env, act, episodes, seed, kEval);
}

// BNL-IDS, BNL-TS, DQN: greedy on the C51 means of the published snapshot.
double Evaluate(const learning::MdpAgent& agent, const std::string& env_name, int episodes,
                std::uint64_t seed) {
  learning::QActor actor(learning::EvaluationRule());
  actor.Install(agent.Learner().Latest());
  core::math::Rng unused(0);  // greedy rules draw nothing
  return EvaluatePolicy(
      [&](const Eigen::VectorXf& obs) { return actor.Act(obs, unused); }, env_name, episodes,
      seed);
}

// Bootstrapped DQN / IDS: greedy on the ensemble mean of the target network.
double Evaluate(const learning::BootstrappedMdpAgent& agent, const std::string& env_name,
                int episodes, std::uint64_t seed) {
  const learning::BootstrappedQNetwork& network = agent.Learner().Target();
  learning::BootstrappedForward forward;
  learning::DecisionWorkspace ws;
  return EvaluatePolicy(
      [&](const Eigen::VectorXf& obs) {
        return learning::EnsembleGreedyAction(network, obs, &forward, &ws);
      },
      env_name, episodes, seed);
}

// The chosen action's statistics at the agent's last decision (exploration_log.hpp).
learning::DecisionRecord LastDecision(const learning::MdpAgent& agent) {
  return agent.Actor().LastRecord();
}

learning::DecisionRecord LastDecision(const learning::BootstrappedMdpAgent& agent, int chosen) {
  const learning::DecisionWorkspace& ws = agent.LastDecision();
  const bool ids =
      std::holds_alternative<learning::MdpInformationDirected>(agent.Config().exploration);
  const auto a = static_cast<Eigen::Index>(chosen);
  return {chosen != agent.LastGreedy(), ids ? ws.zeta2[a] : kNaN, ids ? ws.sigma2[a] : kNaN, kNaN,
          ids ? agent.LastRatio() : kNaN};
}

// The training loop shared by both agent families.
template <typename Agent, typename Config>
MdpRun Train(const Config& config, const MdpRunSettings& settings, std::uint64_t seed,
             std::atomic<std::uint64_t>* progress) {
  envs::DiscreteEnv env = MakeEnv(settings.env);
  core::math::Rng init_rng = core::math::MakeRng(seed, {kInit});
  core::math::Rng action_rng = core::math::MakeRng(seed, {kActions});
  core::math::Rng minibatch_rng = core::math::MakeRng(seed, {kMinibatch});
  core::math::Rng reset_rng = core::math::MakeRng(seed, {kResets});
  core::math::Rng noise_rng = core::math::MakeRng(seed, {kNoise});
  Agent agent(envs::ObsDim(env), envs::NumActions(env), config, init_rng);

  MdpRun run;
  run.seed = seed;
  const double threshold = envs::RewardThreshold(env);
  double train_seconds = 0.0;
  double train_cpu_seconds = 0.0;
  auto started = Clock::now();
  double cpu_started = ThreadCpuSeconds();
  Eigen::VectorXf obs = envs::Reset(env, reset_rng);
  agent.StartEpisode(action_rng);
  learning::Transition t;
  learning::ExplorationLog exploration;
  for (int step = 1; step <= settings.steps; ++step) {
    exploration.Visit(envs::DiscreteStateKey(env));
    const int action = agent.Act(obs, action_rng);
    if constexpr (std::is_same_v<Agent, learning::MdpAgent>) {
      exploration.Decision(LastDecision(agent));
    } else {
      exploration.Decision(LastDecision(agent, action));
    }
    const envs::EnvStep s = envs::Step(env, action);
    t.obs = obs;
    t.action = action;
    t.reward = settings.reward_noise
                   ? envs::NoisyReward(s.reward, envs::kPaperRewardNoiseScale, noise_rng)
                   : s.reward;
    t.next_obs = s.observation;
    t.terminal = s.terminated;
    agent.Observe(t, minibatch_rng);
    if (s.terminated || s.truncated) {
      agent.EndEpisode();
      exploration.EndEpisode();
      ++run.training_episodes;
      obs = envs::Reset(env, reset_rng);
      agent.StartEpisode(action_rng);
    } else {
      obs = s.observation;
    }
    if (progress != nullptr) progress->fetch_add(1, std::memory_order_relaxed);
    if (step % settings.eval_interval == 0 || step == settings.steps) {
      train_seconds += std::chrono::duration<double>(Clock::now() - started).count();
      train_cpu_seconds += ThreadCpuSeconds() - cpu_started;
      const double ret = Evaluate(agent, settings.env, settings.eval_episodes, seed);
      run.evals.push_back({step, train_seconds, ret});
      run.exploration.push_back(exploration.Close(step));
      if (run.first_solved_step < 0 && ret >= threshold) run.first_solved_step = step;
      started = Clock::now();
      cpu_started = ThreadCpuSeconds();
    }
  }
  run.train_seconds = train_seconds;
  run.train_cpu_seconds = train_cpu_seconds;
  run.nonfinite_steps = agent.NonfiniteSteps();
  return run;
}

}  // namespace

MdpRun RunMdp(const learning::MdpAgentConfig& config, const MdpRunSettings& settings,
              std::uint64_t seed, std::atomic<std::uint64_t>* progress) {
  return Train<learning::MdpAgent>(config, settings, seed, progress);
}

MdpRun RunMdp(const learning::BootstrappedMdpAgentConfig& config,
              const MdpRunSettings& settings, std::uint64_t seed,
              std::atomic<std::uint64_t>* progress) {
  return Train<learning::BootstrappedMdpAgent>(config, settings, seed, progress);
}

}  // namespace swarm::bench
