#include "bench/bnl_bench/rollout_command.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "bench/bnl_bench/bandit_command.hpp"
#include "bench/bnl_bench/rollout_input.hpp"
#include "core/envs/continuous_env.hpp"
#include "core/envs/discrete_env.hpp"

namespace swarm::bench {
namespace {

namespace envs = core::envs;

std::string Format(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string Format(int a) { return std::to_string(a); }

std::vector<std::string> FieldNames(std::span<const std::string_view> fields) {
  return {fields.begin(), fields.end()};
}

void AppendState(const Eigen::VectorXd& state, std::string* csv) {
  for (Eigen::Index i = 0; i < state.size(); ++i) *csv += "," + Format(state(i));
  *csv += "\n";
}

// Steps `env` (a DiscreteEnv or ContinuousEnv) from `state` through `actions` (int or double),
// the CSV text of DESIGN.md §5.
template <typename Env, typename Action>
std::string Replay(Env& env, const std::vector<double>& state, const std::vector<Action>& actions) {
  envs::SetStateVector(env, Eigen::Map<const Eigen::VectorXd>(
                                state.data(), static_cast<Eigen::Index>(state.size())));
  std::string csv = "step,action,reward,terminated,truncated";
  for (std::string_view f : envs::StateFields(env)) csv += "," + std::string(f);
  csv += "\n0,,0,0,0";
  AppendState(envs::StateVector(env), &csv);
  for (std::size_t k = 0; k < actions.size(); ++k) {
    envs::EnvStep s;
    if constexpr (std::is_same_v<Action, int>) {
      s = envs::Step(env, actions[k]);
    } else {
      s = envs::Step(env, Eigen::VectorXd::Constant(1, actions[k]));
    }
    csv += std::to_string(k + 1) + "," + Format(actions[k]) + "," + Format(s.reward) + "," +
           (s.terminated ? "1" : "0") + "," + (s.truncated ? "1" : "0");
    AppendState(envs::StateVector(env), &csv);
  }
  return csv;
}

std::string RunDiscrete(envs::DiscreteEnv env, const RolloutOptions& o) {
  const std::vector<double> state =
      ParseStateList(o.state, FieldNames(envs::StateFields(env)), o.env);
  const std::vector<std::string> column = ReadActionColumn(o.actions);
  std::vector<int> actions;
  for (std::size_t k = 0; k < column.size(); ++k) {
    actions.push_back(
        ParseDiscreteAction(column[k], envs::NumActions(env), o.actions, static_cast<int>(k)));
  }
  return Replay(env, state, actions);
}

std::string RunContinuous(envs::ContinuousEnv env, const RolloutOptions& o) {
  const std::vector<double> state =
      ParseStateList(o.state, FieldNames(envs::StateFields(env)), o.env);
  if (envs::ActionDim(env) != 1) {
    throw UsageError("rollout: " + o.env + " has " + std::to_string(envs::ActionDim(env)) +
                     "-dimensional actions; action files hold one number per step");
  }
  const std::vector<std::string> column = ReadActionColumn(o.actions);
  std::vector<double> actions;
  for (std::size_t k = 0; k < column.size(); ++k) {
    actions.push_back(ParseContinuousAction(column[k], o.actions, static_cast<int>(k)));
  }
  return Replay(env, state, actions);
}

}  // namespace

CLI::App* AddRolloutCommand(CLI::App& app, RolloutOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "rollout", "replay an action file from an explicit state (CSV, one row per step)");
  const std::string names =
      std::string(envs::DiscreteEnvNames()) + ", " + std::string(envs::ContinuousEnvNames());
  cmd->add_option("--env", o->env, names)->required();
  cmd->add_option("--state", o->state,
                  "initial state, every field in the order of envs.md, comma separated "
                  "(e.g. CartPole-v1: x,x_dot,theta,theta_dot)")
      ->required();
  cmd->add_option("--actions", o->actions, "CSV with header index,action; one row per step")
      ->required();
  cmd->add_option("--out", o->out, "output CSV file (default: stdout)");
  return cmd;
}

int RunRolloutCommand(const RolloutOptions& o) {
  std::string csv;
  if (std::optional<envs::DiscreteEnv> d = envs::MakeDiscreteEnv(o.env)) {
    csv = RunDiscrete(*d, o);
  } else if (std::optional<envs::ContinuousEnv> c = envs::MakeContinuousEnv(o.env)) {
    csv = RunContinuous(*c, o);
  } else {
    throw UsageError("unknown env '" + o.env + "'; expected one of " +
                     std::string(envs::DiscreteEnvNames()) + ", " +
                     std::string(envs::ContinuousEnvNames()));
  }
  if (o.out.empty()) {
    std::cout << csv << std::flush;
    return 0;
  }
  std::ofstream out(o.out, std::ios::binary);
  out << csv;
  if (!out.flush()) throw std::runtime_error("cannot write " + o.out);
  return 0;
}

}  // namespace swarm::bench
