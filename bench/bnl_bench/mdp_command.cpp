#include "bench/bnl_bench/mdp_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/bnl_bench/bandit_command.hpp"
#include "bench/bnl_bench/bandit_report.hpp"
#include "bench/bnl_bench/eval_curve.hpp"
#include "bench/bnl_bench/mdp_run.hpp"
#include "bench/bnl_bench/parallel_seeds.hpp"
#include "bench/bnl_bench/plot.hpp"
#include "cli/command_line.hpp"
#include "core/envs/discrete_env.hpp"

namespace swarm::bench {
namespace {

namespace fs = std::filesystem;
namespace learning = core::learning;

// The recipe every method shares (chosen before issue 19 on tuning seeds 1000-1004; docs/results/
// mdp.md, "Before the fix"): n-step returns and a higher starting learning rate were what made
// DQN, BNL-TS and BNL-IDS alike solve CartPole in 50k steps. The exploration settings of each
// method are the validation protocol's choice (core/learning/mdp_exploration_defaults.hpp and
// below).
constexpr int kDefaultNStep = 3;
constexpr double kDefaultLr = 2e-3;
// DQN's epsilon schedule: 1 -> 0.05 over the first 10 % of the run, the validation protocol's
// choice (docs/results/mdp.md; 0.01 before it).
constexpr double kDefaultEpsilonFraction = 0.1;
constexpr double kDefaultEpsilonEnd = 0.05;

// The value range of each task's discounted returns (C51 support), gamma = 0.99.
core::math::CategoricalSupport SupportFor(const std::string& env) {
  core::math::CategoricalSupport s;
  if (env == "CartPole-v1") {
    // +1 per step for at most 500 steps: returns in [1, 99.3]; margin for reward noise.
    s.v_min = -10.0;
    s.v_max = 110.0;
  } else if (env == "Acrobot-v1") {
    // -1 per step (0 on the terminating one) for at most 500 steps: returns in [-99.3, 0].
    s.v_min = -110.0;
    s.v_max = 10.0;
  } else if (env == "MountainCar-v0") {
    // -1 per step for at most 200 steps: returns in [-86.6, -1].
    s.v_min = -100.0;
    s.v_max = 10.0;
  } else if (env.find("DoorKey-") != std::string::npos) {
    // One reward in (0, 1) at the goal: returns in [0, 1); margin for reward noise.
    s.v_min = -1.0;
    s.v_max = 2.0;
  } else if (env == "LunarLander-v2") {
    // Shaping differences sum to at most ~ +-250 plus the +-100 terminal; discounted returns
    // stay within about +-300.
    s.v_min = -300.0;
    s.v_max = 300.0;
  }
  return s;
}

// A default for --help: "1", "0.1", "2e-03".
std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void CheckOptions(const MdpOptions& o) {
  if (!core::envs::MakeDiscreteEnv(o.env)) {
    throw UsageError("unknown env '" + o.env + "'; expected one of " +
                     std::string(core::envs::DiscreteEnvNames()));
  }
  if (!learning::ParseMdpAlgorithm(o.algo)) {
    throw UsageError("unknown algorithm '" + o.algo + "'; expected one of " +
                     std::string(learning::MdpAlgorithmNames()));
  }
  if (o.steps <= 0) throw UsageError("--steps must be > 0 (got " + std::to_string(o.steps) + ")");
  if (o.seeds <= 0) throw UsageError("--seeds must be > 0 (got " + std::to_string(o.seeds) + ")");
  if (o.seed_offset < 0) throw UsageError("--seed-offset must be >= 0");
  if (o.threads <= 0) throw UsageError("--threads must be > 0");
  if (o.eval_interval <= 0) throw UsageError("--eval-interval must be > 0");
  if (o.eval_episodes <= 0) throw UsageError("--eval-episodes must be > 0");
  if (o.out.empty()) throw UsageError("--out DIR is required");
  if (o.heads == 0 || o.heads < -1) throw UsageError("--heads must be > 0");
  for (int h : o.hidden_sizes) {
    if (h < 1) throw UsageError("--hidden-sizes must be positive integers");
  }
  for (double v :
       {o.lr, o.ids_lambda, o.ids_p, o.prior_lambda, o.epsilon_anneal_fraction, o.epsilon_end}) {
    if (!std::isfinite(v)) throw UsageError("hyperparameter overrides must be finite");
  }
  if (o.ids_p == 0.0) throw UsageError("--ids-p must be > 0");
  if (o.epsilon_end > 1.0) throw UsageError("--epsilon-end must be in [0, 1]");
}

learning::MdpAgentConfig MakeConfig(const MdpOptions& o, learning::MdpAlgorithm algo) {
  learning::MdpAgentConfig base;
  learning::QLearnerConfig& l = base.learner;
  l.network.support = SupportFor(o.env);
  if (!o.hidden_sizes.empty()) l.network.hidden_sizes = o.hidden_sizes;
  if (o.batch_size > 0) l.batch_size = o.batch_size;
  if (o.prior_lambda > 0.0) l.prior.lambda_prior = o.prior_lambda;
  if (o.target_update_interval > 0) base.target_update_interval = o.target_update_interval;
  if (o.learning_starts > 0) base.learning_starts = o.learning_starts;
  if (o.train_interval > 0) base.train_interval = o.train_interval;
  if (o.train_steps > 0) base.train_steps = o.train_steps;
  base.n_step = o.n_step > 0 ? o.n_step : kDefaultNStep;
  // Decays 100x over the whole run (counted in optimiser steps), like the paper's
  // 1e-3 -> 1e-5 (§VII-B), from a start chosen on the tuning seeds.
  const double lr0 = o.lr > 0.0 ? o.lr : kDefaultLr;
  const std::int64_t train_calls = o.steps / base.train_interval;
  l.lr = core::math::ExponentialDecayLr{
      lr0, lr0 * 1e-2, std::max<std::int64_t>(1, train_calls * base.train_steps)};
  learning::MdpInformationDirected ids;
  if (o.ids_lambda >= 0.0) ids.ids.lambda = o.ids_lambda;
  if (o.ids_p > 0.0) ids.ids.regret_exponent = o.ids_p;
  if (!o.ids_scale.empty()) ids.ids.scale = *core::math::PosteriorScaleFromName(o.ids_scale);
  learning::MdpThompson ts;
  if (o.ts_interval >= 0) ts.resample_interval = o.ts_interval;
  if (!o.ts_scale.empty()) ts.scale = *core::math::PosteriorScaleFromName(o.ts_scale);
  if (algo == learning::MdpAlgorithm::kBnlTs) {
    base.exploration = ts;
  } else {
    base.exploration = ids;
  }
  learning::MdpEpsilonGreedy eps;
  const double fraction =
      o.epsilon_anneal_fraction > 0.0 ? o.epsilon_anneal_fraction : kDefaultEpsilonFraction;
  eps.anneal_transitions = std::max<std::int64_t>(1, static_cast<std::int64_t>(fraction * o.steps));
  eps.epsilon_end = o.epsilon_end >= 0.0 ? o.epsilon_end : kDefaultEpsilonEnd;
  return learning::MakeMdpAgentConfig(algo, base, eps);
}

// The bootstrapped baselines' validation choices (docs/results/mdp.md): BootDQN K = 10 heads,
// BootIDS K = 5 heads and lambda 0.3 (p = 1 as BNL-IDS); the learning rate 2e-3 for both.
constexpr int kBootDqnHeads = 10;
constexpr int kBootIdsHeads = 5;
constexpr double kBootIdsLambda = 0.3;

// The same schedule, network shape and learning rate as the BNL variants for the bootstrapped
// baselines, Bernoulli(0.5) masks (Osband et al. 2016), and their own K and IDS lambda.
learning::BootstrappedMdpAgentConfig MakeBootstrappedConfig(const MdpOptions& options,
                                                            learning::MdpAlgorithm algo) {
  const bool ids_ensemble = algo == learning::MdpAlgorithm::kBootIds;
  MdpOptions o = options;
  if (o.heads <= 0) o.heads = ids_ensemble ? kBootIdsHeads : kBootDqnHeads;
  if (ids_ensemble && o.ids_lambda < 0.0) o.ids_lambda = kBootIdsLambda;
  const learning::MdpAgentConfig shared = MakeConfig(o, learning::MdpAlgorithm::kBnlIds);
  learning::BootstrappedMdpAgentConfig base;
  learning::BootstrappedQLearnerConfig& l = base.learner;
  l.network.hidden_sizes = shared.learner.network.hidden_sizes;
  l.network.support = shared.learner.network.support;
  l.network.init = shared.learner.network.init;
  l.bootstrap.num_models = o.heads;
  l.bootstrap.mask = o.boot_mask == "poisson" ? learning::BootstrapMask::kPoisson
                                              : learning::BootstrapMask::kBernoulli;
  l.discount = shared.learner.discount;
  l.batch_size = shared.learner.batch_size;
  l.replay_capacity = shared.learner.replay_capacity;
  l.adam = shared.learner.adam;
  l.lr = shared.learner.lr;
  l.max_grad_norm = shared.learner.max_grad_norm;
  base.exploration = std::get<learning::MdpInformationDirected>(shared.exploration);
  base.learning_starts = shared.learning_starts;
  base.train_interval = shared.train_interval;
  base.train_steps = shared.train_steps;
  base.target_update_interval = shared.target_update_interval;
  base.n_step = shared.n_step;
  return learning::MakeBootstrappedMdpAgentConfig(algo, base);
}

// The settings both agent families share: the run's options, the network and optimiser of the
// learner, the training schedule and the exploration rule. Keys as summary.json's "config".
template <class AgentConfig>
nlohmann::json SharedSettings(const MdpOptions& o, const AgentConfig& c) {
  const auto& l = c.learner;
  nlohmann::json j = {{"seed_offset", o.seed_offset},
                      {"threads", o.threads},
                      {"eval_interval", o.eval_interval},
                      {"eval_episodes", o.eval_episodes},
                      {"reward_noise", o.reward_noise},
                      {"hidden_sizes", l.network.hidden_sizes},
                      {"atoms", l.network.support.atoms},
                      {"v_min", l.network.support.v_min},
                      {"v_max", l.network.support.v_max},
                      {"discount", l.discount},
                      {"batch_size", l.batch_size},
                      {"replay_capacity", l.replay_capacity},
                      {"lr_start", core::math::LearningRate(l.lr, 0)},
                      {"lr_end", core::math::LearningRate(l.lr, o.steps)},
                      {"max_grad_norm", l.max_grad_norm},
                      {"learning_starts", c.learning_starts},
                      {"train_interval", c.train_interval},
                      {"train_steps", c.train_steps},
                      {"n_step", c.n_step},
                      {"target_update_interval", c.target_update_interval}};
  if (const auto* ids = std::get_if<learning::MdpInformationDirected>(&c.exploration)) {
    j["ids_lambda"] = ids->ids.lambda;
    j["ids_regret_exponent"] = ids->ids.regret_exponent;
    j["ids_scale"] = core::math::PosteriorScaleName(ids->ids.scale);
    j["ids_intrinsic_floor"] = ids->intrinsic_floor;
  }
  return j;
}

nlohmann::json BootstrappedSettings(const MdpOptions& o,
                                    const learning::BootstrappedMdpAgentConfig& c) {
  const learning::BootstrappedQLearnerConfig& l = c.learner;
  nlohmann::json j = SharedSettings(o, c);
  j["heads"] = l.bootstrap.num_models;
  j["mask"] = o.boot_mask;
  j["mask_probability"] = l.bootstrap.probability;
  j["distributional_head"] = l.network.distributional_head;
  j["huber_delta"] = l.huber_delta;
  return j;
}

nlohmann::json Settings(const MdpOptions& o, const learning::MdpAgentConfig& c) {
  const learning::QLearnerConfig& l = c.learner;
  nlohmann::json j = SharedSettings(o, c);
  j["bayesian"] = l.bayesian;
  j["prior_lambda"] = l.prior.lambda_prior;
  j["a0"] = l.prior.a0;
  j["b0"] = l.prior.b0;
  j["refit_samples"] = l.refit_samples;
  if (const auto* eps = std::get_if<learning::MdpEpsilonGreedy>(&c.exploration)) {
    j["epsilon_start"] = eps->epsilon_start;
    j["epsilon_end"] = eps->epsilon_end;
    j["epsilon_anneal_transitions"] = eps->anneal_transitions;
  }
  if (const auto* ts = std::get_if<learning::MdpThompson>(&c.exploration)) {
    j["thompson_resample_interval"] = ts->resample_interval;
    j["thompson_scale"] = core::math::PosteriorScaleName(ts->scale);
  }
  return j;
}

nlohmann::json Summary(const MdpOptions& o, const std::vector<MdpRun>& runs,
                       const nlohmann::json& settings) {
  std::vector<double> finals, seconds;
  nlohmann::json per_seed = nlohmann::json::array();
  int solved = 0;
  for (const MdpRun& r : runs) {
    finals.push_back(r.FinalReturn());
    seconds.push_back(r.train_seconds);
    solved += r.FinalReturn() >= core::envs::RewardThreshold(*core::envs::MakeDiscreteEnv(o.env));
    per_seed.push_back({{"seed", r.seed},
                        {"final_return", r.FinalReturn()},
                        {"first_solved_step", r.first_solved_step},
                        {"training_episodes", r.training_episodes},
                        {"wall_seconds", r.train_seconds},
                        {"train_cpu_seconds", r.train_cpu_seconds},
                        {"steps_per_second", o.steps / std::max(r.train_seconds, 1e-9)},
                        {"nonfinite_steps", r.nonfinite_steps}});
  }
  const MeanStd f = Summarise(finals);
  const MeanStd w = Summarise(seconds);
  return {{"algo", o.algo},
          {"env", o.env},
          {"steps", o.steps},
          {"seeds", o.seeds},
          {"final_mean", f.mean},
          {"final_std", f.std},
          {"wall_seconds_mean", w.mean},
          {"steps_per_second_mean", o.steps / std::max(w.mean, 1e-9)},
          {"reward_threshold", core::envs::RewardThreshold(*core::envs::MakeDiscreteEnv(o.env))},
          {"seeds_solved_at_end", solved},
          {"per_seed", per_seed},
          {"config", settings}};
}

}  // namespace

CLI::App* AddMdpCommand(CLI::App& app, MdpOptions* o) {
  CLI::App* cmd = app.add_subcommand("mdp", "discrete-action MDPs (paper §VII-B)");
  cmd->add_option("--env", o->env, core::envs::DiscreteEnvNames().data())->capture_default_str();
  cmd->add_option("--algo", o->algo, "bnl-ids | bnl-ts | dqn | boot-dqn | boot-ids")
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "environment steps of training per seed")
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "number of seeds")->capture_default_str();
  cmd->add_option("--seed-offset", o->seed_offset, "first seed (tune on 1000+, report 0..)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (created)")->required();
  cmd->add_option("--threads", o->threads, "seeds run in parallel")->capture_default_str();
  cmd->add_option("--eval-interval", o->eval_interval, "steps between greedy evaluations")
      ->capture_default_str();
  cmd->add_option("--eval-episodes", o->eval_episodes, "episodes per evaluation")
      ->capture_default_str();
  cmd->add_flag("--reward-noise", o->reward_noise,
                "train on rewards with heteroscedastic noise, variance 0.1 |r| (§VII-B)");
  cli::Choice(cmd->add_option("--progress", o->progress,
                              "progress line on stderr (auto: when it is a terminal)"),
              {"auto", "on", "off"}, o->progress);
  cmd->add_option("--lr", o->lr, "initial learning rate (decays 100x over the run; default 2e-3)");
  cmd->add_option("--target-update-interval", o->target_update_interval,
                  "steps between target syncs and posterior refits (default 500)");
  cmd->add_option("--learning-starts", o->learning_starts,
                  "transitions before the first train step (default 1000)");
  cmd->add_option("--batch-size", o->batch_size, "minibatch size (default 32)");
  cmd->add_option("--train-steps", o->train_steps,
                  "minibatch steps per train call (default 1)");
  cmd->add_option("--train-interval", o->train_interval,
                  "environment steps between train calls (default 1)");
  cmd->add_option("--n-step", o->n_step, "rewards per Bellman backup (default 3)");
  cmd->add_option("--hidden-sizes", o->hidden_sizes,
                  "hidden layer widths, e.g. 64,64 (default: 64,64, paper §VII-B)")
      ->delimiter(',');
  cmd->add_option("--ids-lambda", o->ids_lambda,
                  "IDS confidence width, Eq. 10 (default " + Number(learning::kMdpIdsLambda) +
                      "; boot-ids " + Number(kBootIdsLambda) + ")");
  cmd->add_option("--ids-p", o->ids_p,
                  "IDS regret exponent p of Delta^p / I (default " +
                      Number(learning::kMdpIdsRegretExponent) + ")");
  cli::Choice(cmd->add_option("--ids-scale", o->ids_scale,
                              "IDS epistemic variance: unit = phi' Sigma phi (Eq. 7), "
                              "noise-scaled = times b/(a-1)"),
              {"unit", "noise-scaled"},
              std::string(core::math::PosteriorScaleName(learning::kMdpIdsScale)));
  cmd->add_option("--ts-interval", o->ts_interval,
                  "bnl-ts: decisions between posterior draws, 0 = once per episode (default " +
                      std::to_string(learning::kMdpThompsonInterval) + ")");
  cli::Choice(cmd->add_option("--ts-scale", o->ts_scale,
                              "bnl-ts draws: unit = N(mu, Sigma), noise-scaled = sigma^2 ~ "
                              "IG(a, b) too"),
              {"unit", "noise-scaled"},
              std::string(core::math::PosteriorScaleName(learning::kMdpThompsonScale)));
  cmd->add_option("--prior-lambda", o->prior_lambda, "posterior prior precision (default 1)");
  cmd->add_option("--epsilon-anneal-fraction", o->epsilon_anneal_fraction,
                  "DQN: fraction of the run over which epsilon decays 1 -> epsilon-end (default 0.1)");
  cmd->add_option("--epsilon-end", o->epsilon_end,
                  "DQN: final epsilon (default " + Number(kDefaultEpsilonEnd) + ")");
  cmd->add_option("--heads", o->heads,
                  "boot-dqn, boot-ids: bootstrapped Q-heads K (default " +
                      std::to_string(kBootDqnHeads) + " for boot-dqn, " +
                      std::to_string(kBootIdsHeads) + " for boot-ids)");
  cli::Choice(cmd->add_option("--boot-mask", o->boot_mask,
                              "boot-dqn, boot-ids: bootstrap mask, Bernoulli(0.5) or Poisson(1)"),
              {"bernoulli", "poisson"}, o->boot_mask);
  return cmd;
}

namespace {

// Trains every seed of the agent `config` describes and writes summary.json, curves.csv and
// the plots.
template <typename Config>
int RunAndReport(const MdpOptions& o, const Config& config, const nlohmann::json& settings_json) {
  try {
    learning::Validate(config);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  MdpRunSettings settings;
  settings.env = o.env;
  settings.steps = o.steps;
  settings.eval_interval = o.eval_interval;
  settings.eval_episodes = o.eval_episodes;
  settings.reward_noise = o.reward_noise;
  fs::create_directories(o.out);
  const std::vector<MdpRun> runs = RunEverySeed<MdpRun>(
      o, [&](std::uint64_t seed, std::atomic<std::uint64_t>* steps_done) {
        return RunMdp(config, settings, seed, steps_done);
      });
  const nlohmann::json summary = Summary(o, runs, settings_json);
  WriteJson(summary, fs::path(o.out) / "summary.json");
  WriteCurvesCsv(runs, fs::path(o.out) / "curves.csv");
  std::vector<SeedExploration> exploration;
  for (const MdpRun& r : runs) exploration.push_back({r.seed, r.exploration});
  WriteExplorationCsv(exploration, fs::path(o.out) / "exploration.csv");
  PlotRun("plot_mdp.py", fs::path(o.out));
  std::printf("%-8s %s seeds=%d steps=%d final return %.1f +- %.1f, solved %d/%d, %.0f steps/s\n",
              o.algo.c_str(), o.env.c_str(), o.seeds, o.steps, summary["final_mean"].get<double>(),
              summary["final_std"].get<double>(), summary["seeds_solved_at_end"].get<int>(),
              o.seeds, summary["steps_per_second_mean"].get<double>());
  return 0;
}

}  // namespace

int RunMdpCommand(const MdpOptions& o) {
  CheckOptions(o);
  const learning::MdpAlgorithm algo = *learning::ParseMdpAlgorithm(o.algo);
  if (learning::IsBootstrapped(algo)) {
    const learning::BootstrappedMdpAgentConfig config = MakeBootstrappedConfig(o, algo);
    return RunAndReport(o, config, BootstrappedSettings(o, config));
  }
  const learning::MdpAgentConfig config = MakeConfig(o, algo);
  return RunAndReport(o, config, Settings(o, config));
}

}  // namespace swarm::bench
