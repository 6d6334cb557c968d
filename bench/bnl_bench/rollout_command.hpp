#pragma once
/// `bnl-bench rollout`: replays an action file from an explicit state, one env step per action,
/// so a recorded Gymnasium episode can be checked step by step (DESIGN.md §5).
///
///   bnl-bench rollout --env NAME --state v1,v2,... --actions FILE [--out FILE.csv]
///
/// NAME is any DiscreteEnv or ContinuousEnv name (core/envs/discrete_env.hpp,
/// continuous_env.hpp). --state gives every state field in the order of envs.md (e.g.
/// x,x_dot,theta,theta_dot for CartPole-v1); the time limit counts from this state. FILE is a
/// CSV with the header `index,action` and rows k = 0, 1, ...: an integer in [0, n) for a discrete
/// env, any finite number for a continuous one: outside the action box it is accepted as
/// Gymnasium accepts it, the env clipping it for the dynamics (rollout_input.hpp).
///
/// Output (stdout, or FILE.csv with --out): CSV `step,action,reward,terminated,truncated,<state
/// fields>`. Row 0 is the initial state (empty action, reward 0, flags 0); row k >= 1 is the
/// state after the k-th action with that step's reward and flags (0/1). Every action is applied,
/// also after terminated or truncated (the env's own behaviour there, e.g. CartPole's reward 0).
/// Numbers are printed with %.17g, so they read back to the same doubles. Nothing is written
/// unless every input is valid.

#include <CLI/CLI.hpp>
#include <string>

namespace swarm::bench {

struct RolloutOptions {
  std::string env;
  std::string state;    ///< comma-separated state values
  std::string actions;  ///< path of the action CSV
  std::string out;      ///< output CSV path; empty: stdout
};

/// Registers the subcommand and its options on `app`; the options are written into *options.
CLI::App* AddRolloutCommand(CLI::App& app, RolloutOptions* options);

/// Runs the replay and returns 0. Throws UsageError (bad env, state or action file) and
/// std::runtime_error (output not writable).
int RunRolloutCommand(const RolloutOptions& options);

}  // namespace swarm::bench
