#pragma once
/// The single-process BNL agent for episodic MDPs (paper §V-B, §VII-B): a QLearner and a QActor
/// driven on the usual DQN schedule. It is what `bnl-bench mdp` runs; the swarm runs the same two
/// halves in separate processes (robot agents act, the central learner trains).
///
/// Per environment step, Observe(t):
///   1. the learner stores t in its replay buffer (as n-step transitions when n_step > 1;
///      EndEpisode flushes the last ones of a truncated episode);
///   2. the actor absorbs the same (n-step) transitions by rank-one updates of its posteriors
///      (BNL variants), so its targets are the learner's refit targets;
///   3. after `learning_starts` transitions, every `train_interval` steps the learner takes
///      `train_steps` minibatch steps;
///   4. every `target_update_interval` steps the learner publishes (target sync + posterior
///      refit) and the actor installs the new model.
///
/// Variants are configuration (MakeMdpAgentConfig): BNL-IDS (IDS on posteriors + C51, Eq. 9-12),
/// BNL-TS (= BDQN: Thompson on the same posteriors), DQN (the same C51 network, no posteriors,
/// epsilon-greedy). The bootstrapped baselines (Bootstrapped DQN, Bootstrapped IDS) share the
/// algorithm names and the schedule but not the learner: bootstrapped_mdp_agent.hpp.

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

#include "core/learning/mdp_exploration.hpp"
#include "core/learning/n_step.hpp"
#include "core/learning/q_actor.hpp"
#include "core/learning/q_learner.hpp"
#include "core/learning/transition.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

enum class MdpAlgorithm { kBnlIds, kBnlTs, kDqn, kBootDqn, kBootIds };

/// "bnl-ids", "bnl-ts", "dqn", "boot-dqn", "boot-ids"; nullopt otherwise.
std::optional<MdpAlgorithm> ParseMdpAlgorithm(std::string_view name);
std::string_view MdpAlgorithmName(MdpAlgorithm algorithm);
/// Every name ParseMdpAlgorithm accepts, comma-separated (for messages and --help).
std::string_view MdpAlgorithmNames();
/// Bootstrapped DQN and Bootstrapped IDS (BootstrappedMdpAgent, not MdpAgent).
bool IsBootstrapped(MdpAlgorithm algorithm);

struct MdpAgentConfig {
  QLearnerConfig learner{};
  MdpExploration exploration{MdpInformationDirected{}};
  int learning_starts{1000};         ///< transitions stored before the first train step, >= 1
  int train_interval{1};             ///< environment steps between train calls, >= 1
  int train_steps{1};                ///< minibatch steps per train call, >= 1
  int target_update_interval{500};   ///< environment steps between publications, >= 1
  bool local_posterior_updates{true};  ///< rank-one updates between publications (BNL)
  int n_step{1};  ///< the learner stores and the actor absorbs n-step transitions, >= 1
};

/// Throws std::invalid_argument if a field is out of range or the rule needs posteriors that a
/// non-Bayesian learner does not have.
void Validate(const MdpAgentConfig& config);

/// `base` with the variant's learner and exploration: BNL-IDS and BNL-TS keep base.learner with
/// bayesian = true and take IDS / Thompson; DQN sets bayesian = false and takes `epsilon`.
/// Throws std::invalid_argument for a bootstrapped algorithm (MakeBootstrappedMdpAgentConfig).
MdpAgentConfig MakeMdpAgentConfig(MdpAlgorithm algorithm, const MdpAgentConfig& base,
                                  const MdpEpsilonGreedy& epsilon = {});

/// The rule that evaluates a trained model without exploration: greedy on the C51 means, the same
/// for every variant (mdp_exploration.hpp, "Decision").
MdpGreedy EvaluationRule();

class MdpAgent {
 public:
  MdpAgent(int obs_dim, int num_actions, const MdpAgentConfig& config, math::Rng& init_rng);

  void StartEpisode(math::Rng& rng) { actor_.StartEpisode(rng); }
  int Act(const Eigen::Ref<const Eigen::VectorXf>& obs, math::Rng& rng) {
    return actor_.Act(obs, rng);
  }
  /// Steps 1-4 of the file comment. rng draws the minibatches.
  void Observe(const Transition& t, math::Rng& rng);
  /// The episode ended (terminated or truncated): the pending n-step windows are stored and
  /// absorbed (steps 1-2).
  void EndEpisode();
  /// Step 3 on demand: `steps` minibatch steps on the replay buffer, whatever the schedule
  /// (nothing without data). Observe calls it on the schedule; a caller that drives training
  /// itself (the Python package) calls it directly. rng draws the minibatches.
  void Train(int steps, math::Rng& rng);
  /// Step 4 on demand: the learner publishes (target sync, posterior refit, version + 1) and the
  /// actor installs the new model.
  void Publish();

  const QLearner& Learner() const { return learner_; }
  const MdpAgentConfig& Config() const { return config_; }
  const QActor& Actor() const { return actor_; }
  /// Environment steps observed.
  std::int64_t Steps() const { return steps_; }
  /// Sum of non-finite minibatch steps skipped.
  int NonfiniteSteps() const { return nonfinite_steps_; }

 private:
  // ready_'s n-step transitions into the replay buffer and, by rank-one updates, into the
  // actor's posteriors: both regress on the same targets.
  void Absorb();

  MdpAgentConfig config_;
  QLearner learner_;
  QActor actor_;
  NStepAccumulator n_step_;
  std::vector<Transition> ready_;
  std::int64_t steps_{0};
  int nonfinite_steps_{0};
};

}  // namespace swarm::core::learning
