#include "bench/bnl_bench/bandit_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <variant>
#include <vector>

#include "bench/bnl_bench/bandit_report.hpp"
#include "bench/bnl_bench/bandit_run.hpp"
#include "bench/bnl_bench/parallel_seeds.hpp"
#include "bench/bnl_bench/plot.hpp"
#include "cli/command_line.hpp"
#include "cli/data_path.hpp"
#include "core/envs/mushroom.hpp"

namespace swarm::bench {
namespace {

namespace fs = std::filesystem;
namespace learning = core::learning;

std::string ReadDatasetText(const std::string& path) {
  // cli/data_path.hpp: the installed share/bnl-swarm/ holds data/mushroom (cmake/install.cmake).
  const fs::path p = cli::ResolveDataPath(path);
  std::error_code ec;
  if (!fs::exists(p, ec)) {
    throw UsageError("dataset not found: '" + path + "' in the current folder " +
                     fs::current_path().string() + " (" + cli::kDataPathRule +
                     "); pass --dataset PATH");
  }
  if (fs::is_directory(p, ec)) throw UsageError("dataset '" + path + "' is a directory");
  std::ifstream in(p, std::ios::binary);
  if (!in) throw UsageError("cannot open dataset '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (buffer.str().empty()) throw UsageError("dataset '" + path + "' is empty");
  return buffer.str();
}

learning::BanditAgentConfig MakeConfig(const BanditOptions& o) {
  learning::BanditAgentConfig c;
  c.model.nn_update_interval = o.nn_update_interval;
  c.model.blr_update_interval = o.blr_update_interval;
  c.ids.lambda = o.lambda;
  if (o.initial_pulls >= 0) c.initial_pulls = o.initial_pulls;
  if (o.lr > 0.0 || o.lr_decay >= 0.0) {
    const double lr0 = o.lr > 0.0 ? o.lr : core::math::LearningRate(c.model.network.lr, 0);
    c.model.network.lr =
        o.lr_decay > 0.0
            ? core::math::LrSchedule{core::math::InverseTimeDecayLr{lr0, o.lr_decay, 1.0}}
            : core::math::LrSchedule{core::math::ConstantLr{lr0}};
  }
  if (o.weight_decay >= 0.0) c.model.network.weight_decay = o.weight_decay;
  c.model.network.optimizer =
      o.optimizer == "rmsprop" ? learning::OptimizerKind::kRmsProp : learning::OptimizerKind::kAdam;
  return c;
}

void CheckOptions(const BanditOptions& o) {
  if (!learning::ParseBanditAlgorithm(o.algo)) {
    throw UsageError("unknown algorithm '" + o.algo +
                     "'; expected one of bnl-ids, bnl-ts, boot-ts, bnn-ts, uniform, greedy");
  }
  if (o.steps <= 0) throw UsageError("--steps must be > 0 (got " + std::to_string(o.steps) + ")");
  if (o.seeds <= 0) throw UsageError("--seeds must be > 0 (got " + std::to_string(o.seeds) + ")");
  if (o.seed_offset < 0) throw UsageError("--seed-offset must be >= 0");
  if (o.threads <= 0) throw UsageError("--threads must be > 0");
  if (o.nn_update_interval <= 0) throw UsageError("--nn-update-interval must be > 0");
  if (o.blr_update_interval <= 0) throw UsageError("--blr-update-interval must be > 0");
  if (!std::isfinite(o.lambda) || o.lambda < 0.0) {
    throw UsageError("--lambda must be finite and >= 0 (got " + std::to_string(o.lambda) + ")");
  }
  if (!std::isfinite(o.lr) || o.lr == 0.0) throw UsageError("--lr must be finite and > 0");
  if (!std::isfinite(o.weight_decay)) throw UsageError("--weight-decay must be finite");
  if (o.optimizer != "adam" && o.optimizer != "rmsprop") {
    throw UsageError("--optimizer must be adam or rmsprop");
  }
  if (o.out.empty()) throw UsageError("--out DIR is required");
}

nlohmann::json Settings(const BanditOptions& o, const learning::BanditAgentConfig& c) {
  const learning::NetworkTrainingConfig& n = c.model.network;
  return {{"dataset", o.dataset},
          {"seed_offset", o.seed_offset},
          {"threads", o.threads},
          {"nn_update_interval", c.model.nn_update_interval},
          {"blr_update_interval", c.model.blr_update_interval},
          {"lambda", c.ids.lambda},
          {"regret_exponent", c.ids.regret_exponent},
          {"hidden_sizes", n.hidden_sizes},
          {"batch_size", n.batch_size},
          {"steps_per_retrain", n.steps_per_retrain},
          {"optimizer", o.optimizer},
          {"lr", core::math::LearningRate(n.lr, 0)},
          {"lr_at_step_99", core::math::LearningRate(n.lr, 99)},
          {"restart_schedule", n.restart_schedule},
          {"max_grad_norm", n.max_grad_norm},
          {"weight_decay", n.weight_decay},
          {"hidden_bias_init", n.init.hidden_bias},
          {"a0", c.model.prior.a0},
          {"b0", c.model.prior.b0},
          {"lambda_prior", c.model.prior.lambda_prior},
          {"initial_pulls", c.initial_pulls},
          {"bootstrap_models", c.bootstrap.num_models},
          {"bootstrap_probability", c.bootstrap.probability},
          {"bnn_prior_sigma", c.bnn.prior_sigma},
          {"bnn_initial_sigma", c.bnn.initial_sigma}};
}

// Runs every seed, `threads` at a time; results are stored by seed index.
std::vector<BanditRun> RunSeeds(const core::envs::MushroomBandit& env, const BanditOptions& o,
                                learning::BanditAlgorithm algo,
                                const learning::BanditAgentConfig& config, bool show_progress) {
  std::vector<BanditRun> runs(static_cast<std::size_t>(o.seeds));
  RunSeedsInParallel(o.seeds, o.threads, show_progress, o.algo,
                     static_cast<double>(o.steps) * o.seeds,
                     [&](int k, std::atomic<std::uint64_t>* steps_done) {
                       runs[static_cast<std::size_t>(k)] =
                           RunBandit(env, algo, config, o.steps,
                                     static_cast<std::uint64_t>(o.seed_offset + k), steps_done);
                     });
  return runs;
}

}  // namespace

CLI::App* AddBanditCommand(CLI::App& app, BanditOptions* o) {
  CLI::App* cmd = app.add_subcommand("bandit", "Mushroom contextual bandit (paper §VII-A)");
  cmd->add_option("--algo", o->algo, "bnl-ids | bnl-ts | boot-ts | bnn-ts | uniform | greedy")
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "decisions per run")->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "number of seeds (runs)")->capture_default_str();
  cmd->add_option("--seed-offset", o->seed_offset, "first seed (tune on 1000+, report 0..)")
      ->capture_default_str();
  cmd->add_option("--dataset", o->dataset,
                  std::string("UCI agaricus-lepiota.data (") + cli::kDataPathRule + ")")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (created)")->required();
  cmd->add_option("--nn-update-interval", o->nn_update_interval, "network retrain every K steps")
      ->capture_default_str();
  cmd->add_option("--blr-update-interval", o->blr_update_interval,
                  "posterior rank-one updates every M steps")
      ->capture_default_str();
  cmd->add_option("--lambda", o->lambda, "IDS confidence width (Eq. 10)")->capture_default_str();
  cmd->add_option("--threads", o->threads, "seeds run in parallel")->capture_default_str();
  cmd->add_option("--lr", o->lr, "learning rate of every network (default: the tuned value)");
  cmd->add_option("--weight-decay", o->weight_decay,
                  "decoupled weight decay of every network (default: the tuned value)");
  cmd->add_option("--lr-decay", o->lr_decay,
                  "inverse-time decay rate per step, restarted each retrain (0 = constant)");
  cmd->add_option("--initial-pulls", o->initial_pulls,
                  "round-robin pulls per action before the agent decides (default: library)");
  cli::Choice(cmd->add_option("--optimizer", o->optimizer, "optimizer of every network"),
              {"adam", "rmsprop"}, o->optimizer);
  cli::Choice(cmd->add_option("--progress", o->progress,
                              "progress line on stderr (auto: when it is a terminal)"),
              {"auto", "on", "off"}, o->progress);
  return cmd;
}

int RunBanditCommand(const BanditOptions& o) {
  CheckOptions(o);
  const learning::BanditAlgorithm algo = *learning::ParseBanditAlgorithm(o.algo);
  const learning::BanditAgentConfig config = MakeConfig(o);
  learning::Validate(config);
  const core::envs::MushroomData data = core::envs::ParseMushroom(ReadDatasetText(o.dataset));
  const core::envs::MushroomBandit env(data);
  fs::create_directories(o.out);
  const std::vector<BanditRun> runs = RunSeeds(env, o, algo, config, ProgressWanted(o.progress));
  const nlohmann::json summary = MakeSummary(runs, o.algo.c_str(), o.steps, Settings(o, config));
  WriteJson(summary, fs::path(o.out) / "summary.json");
  WriteRegretCsv(runs, fs::path(o.out) / "regret.csv");
  WriteRegretPerSeedCsv(runs, fs::path(o.out) / "regret_per_seed.csv");
  PlotRun("plot_bandit.py", fs::path(o.out));
  std::printf(
      "%-8s seeds=%d steps=%d final pseudo-regret %.1f +- %.1f, realised %.1f +- %.1f, "
      "wall %.3f s/run, collapsed %d\n",
      o.algo.c_str(), o.seeds, o.steps, summary["final_mean"].get<double>(),
      summary["final_std"].get<double>(), summary["final_realised_mean"].get<double>(),
      summary["final_realised_std"].get<double>(), summary["wall_seconds_mean"].get<double>(),
      summary["collapsed_runs"].get<int>());
  return 0;
}

}  // namespace swarm::bench
