#include "bench/bnl_bench/control_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/bnl_bench/bandit_command.hpp"
#include "bench/bnl_bench/bandit_report.hpp"
#include "bench/bnl_bench/eval_curve.hpp"
#include "bench/bnl_bench/control_run.hpp"
#include "bench/bnl_bench/parallel_seeds.hpp"
#include "bench/bnl_bench/plot.hpp"
#include "cli/command_line.hpp"
#include "core/envs/continuous_env.hpp"

namespace swarm::bench {
namespace {

namespace fs = std::filesystem;
namespace learning = core::learning;

void CheckOptions(const ControlOptions& o) {
  if (!core::envs::MakeContinuousEnv(o.env)) {
    throw UsageError("unknown env '" + o.env + "'; expected one of " +
                     std::string(core::envs::ContinuousEnvNames()));
  }
  if (o.algo != "ddpg" && o.algo != "bddpg") {
    throw UsageError("unknown algorithm '" + o.algo + "'; expected one of ddpg, bddpg");
  }
  if (o.steps <= 0) throw UsageError("--steps must be > 0 (got " + std::to_string(o.steps) + ")");
  if (o.seeds <= 0) throw UsageError("--seeds must be > 0 (got " + std::to_string(o.seeds) + ")");
  if (o.seed_offset < 0) throw UsageError("--seed-offset must be >= 0");
  if (o.threads <= 0) throw UsageError("--threads must be > 0");
  if (o.eval_interval <= 0) throw UsageError("--eval-interval must be > 0");
  if (o.draw_interval == 0 || o.draw_interval < -1) throw UsageError("--draw-interval must be >= 1");
  if (o.eval_episodes <= 0) throw UsageError("--eval-episodes must be > 0");
  if (o.refit_samples == 0 || o.refit_samples < -1) throw UsageError("--refit-samples must be >= 1");
  if (o.out.empty()) throw UsageError("--out DIR is required");
}

// The one configuration of both algorithms: the paper's networks and learning rate, decayed
// 1e-3 -> 1e-5 over the run's train steps; BDDPG differs only by `bayesian`.
learning::DdpgConfig MakeConfig(const ControlOptions& o) {
  learning::DdpgConfig c;
  const std::int64_t horizon = std::max<std::int64_t>(1, o.steps);
  c.actor_lr = core::math::ExponentialDecayLr{1e-3, 1e-5, horizon};
  c.critic_lr = core::math::ExponentialDecayLr{1e-3, 1e-5, horizon};
  c.noise_anneal_steps = std::max<std::int64_t>(1, o.steps / 2);
  c.learning_starts = std::min(c.learning_starts, std::max(c.batch_size, o.steps / 10));
  c.bayesian = o.algo == "bddpg";
  if (o.draw_interval > 0) c.draw_interval = o.draw_interval;
  if (!o.draw_scale.empty()) c.draw_scale = *core::math::PosteriorScaleFromName(o.draw_scale);
  if (o.refit_samples > 0) c.refit_samples = o.refit_samples;
  return c;
}

nlohmann::json Settings(const ControlOptions& o, const learning::DdpgConfig& c) {
  return {{"seed_offset", o.seed_offset},
          {"threads", o.threads},
          {"eval_interval", o.eval_interval},
          {"eval_episodes", o.eval_episodes},
          {"hidden_sizes", c.hidden_sizes},
          {"discount", c.discount},
          {"batch_size", c.batch_size},
          {"replay_capacity", c.replay_capacity},
          {"lr_start", core::math::LearningRate(c.critic_lr, 0)},
          {"lr_end", core::math::LearningRate(c.critic_lr, o.steps)},
          {"tau", c.tau},
          {"learning_starts", c.learning_starts},
          {"noise_start", c.noise_start},
          {"noise_end", c.noise_end},
          {"noise_anneal_steps", c.noise_anneal_steps},
          {"bayesian", c.bayesian},
          {"prior_lambda", c.prior.lambda_prior},
          {"a0", c.prior.a0},
          {"b0", c.prior.b0},
          {"refit_interval", c.refit_interval},
          {"refit_samples", c.refit_samples},
          {"draw_interval", c.draw_interval},
          {"draw_scale", core::math::PosteriorScaleName(c.draw_scale)}};
}

nlohmann::json Summary(const ControlOptions& o, const std::vector<ControlRun>& runs,
                       const nlohmann::json& settings) {
  std::vector<double> finals, seconds;
  nlohmann::json per_seed = nlohmann::json::array();
  for (const ControlRun& r : runs) {
    finals.push_back(r.FinalReturn());
    seconds.push_back(r.train_seconds);
    per_seed.push_back({{"seed", r.seed},
                        {"final_return", r.FinalReturn()},
                        {"training_episodes", r.training_episodes},
                        {"wall_seconds", r.train_seconds},
                        {"steps_per_second", o.steps / std::max(r.train_seconds, 1e-9)},
                        {"nonfinite_steps", r.nonfinite_steps},
                        {"posterior_refits", r.posterior_refits}});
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
          {"per_seed", per_seed},
          {"config", settings}};
}

// training_curves.csv: curves.csv's columns (eval_curve.hpp) over ControlRun::training, the
// mean return of the behaviour policy's episodes per interval ("nan" when none ended).
void WriteTrainingCurvesCsv(const std::vector<ControlRun>& runs, const fs::path& path) {
  struct TrainingCurve {
    std::uint64_t seed;
    std::vector<EvalPoint> evals;
  };
  std::vector<TrainingCurve> curves;
  for (const ControlRun& r : runs) curves.push_back({r.seed, r.training});
  WriteCurvesCsv(curves, path);
}

}  // namespace

CLI::App* AddControlCommand(CLI::App& app, ControlOptions* o) {
  CLI::App* cmd = app.add_subcommand("control", "continuous control, DDPG vs BDDPG (paper §V-C)");
  cmd->add_option("--env", o->env, core::envs::ContinuousEnvNames().data())->capture_default_str();
  cmd->add_option("--algo", o->algo, "ddpg | bddpg")->capture_default_str();
  cmd->add_option("--steps", o->steps, "environment steps of training per seed")
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "number of seeds")->capture_default_str();
  cmd->add_option("--seed-offset", o->seed_offset, "first seed (tune on 1000+, report 0..)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (created)")->required();
  cmd->add_option("--threads", o->threads, "seeds run in parallel")->capture_default_str();
  cmd->add_option("--eval-interval", o->eval_interval, "steps between policy evaluations")
      ->capture_default_str();
  cmd->add_option("--eval-episodes", o->eval_episodes, "episodes per evaluation")
      ->capture_default_str();
  cli::Choice(cmd->add_option("--progress", o->progress,
                              "progress line on stderr (auto: when it is a terminal)"),
              {"auto", "on", "off"}, o->progress);
  const learning::DdpgConfig defaults;
  cmd->add_option("--draw-interval", o->draw_interval,
                  "bddpg: train steps a critic draw is held, >= 1 (default " +
                      std::to_string(defaults.draw_interval) + ")");
  cli::Choice(cmd->add_option("--draw-scale", o->draw_scale,
                              "bddpg: critic draws N(mu, Sigma) (unit) or with sigma^2 ~ IG(a, b)"),
              {"unit", "noise-scaled"},
              std::string(core::math::PosteriorScaleName(defaults.draw_scale)));
  cmd->add_option("--refit-samples", o->refit_samples,
                  "bddpg: newest replay transitions each posterior refit uses, >= 1 (default " +
                      std::to_string(defaults.refit_samples) + ")");
  return cmd;
}

int RunControlCommand(const ControlOptions& o) {
  CheckOptions(o);
  const learning::DdpgConfig config = MakeConfig(o);
  try {
    learning::Validate(config);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  ControlRunSettings settings;
  settings.env = o.env;
  settings.steps = o.steps;
  settings.eval_interval = o.eval_interval;
  settings.eval_episodes = o.eval_episodes;
  fs::create_directories(o.out);
  const std::vector<ControlRun> runs = RunEverySeed<ControlRun>(
      o, [&](std::uint64_t seed, std::atomic<std::uint64_t>* steps_done) {
        return RunControl(config, settings, seed, steps_done);
      });
  const nlohmann::json summary = Summary(o, runs, Settings(o, config));
  WriteJson(summary, fs::path(o.out) / "summary.json");
  WriteCurvesCsv(runs, fs::path(o.out) / "curves.csv");
  WriteTrainingCurvesCsv(runs, fs::path(o.out) / "training_curves.csv");
  PlotRun("plot_mdp.py", fs::path(o.out));  // the same curves.csv columns as bnl-bench mdp
  std::printf("%-6s %s seeds=%d steps=%d final return %.1f +- %.1f, %.0f steps/s\n",
              o.algo.c_str(), o.env.c_str(), o.seeds, o.steps,
              summary["final_mean"].get<double>(), summary["final_std"].get<double>(),
              summary["steps_per_second_mean"].get<double>());
  return 0;
}

}  // namespace swarm::bench
