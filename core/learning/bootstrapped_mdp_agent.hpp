#pragma once
/// The single-process bootstrapped MDP baselines (paper §VII-B, the Fig. 5 comparison):
/// a BootstrappedQLearner driven on the DQN schedule of MdpAgent (mdp_agent.hpp), acting with
/// its online network.
///
///  - Bootstrapped DQN (Osband et al. 2016, Algorithm 1): at the start of every episode one head
///    k ~ U{0..K-1} is drawn and the episode follows argmax_a Q_k(x, a), a temporally consistent
///    approximate Thompson sample.
///  - Bootstrapped IDS (Nikolov et al. 2019): the ensemble mean mu_a(x) and variance
///    zeta_a^2(x) of the heads (EnsembleStatistics) take the places of BNL-IDS's C51 mean and
///    posterior variance, the C51 head gives the return variance, and the rule is BNL-IDS's own
///    (mdp_exploration.hpp): Eq. 12 with its floor for sigma_a^2, then argmin_a Delta_a^2 / I_a
///    (Eq. 9-11). The two agents differ only in where mu and zeta come from.
///
/// Per environment step, Observe(t): (1) the learner stores t with a fresh mask (n-step
/// transitions when n_step > 1); (2) after `learning_starts` transitions, every
/// `train_interval` steps, `train_steps` minibatch steps; (3) every `target_update_interval`
/// steps the target network is synced. Evaluation is greedy on the ensemble mean of the target
/// network (EnsembleGreedyAction), as BNL is evaluated on its published target network.
/// A decision allocates nothing once the buffers are sized.

#include <Eigen/Core>
#include <cstdint>
#include <variant>
#include <vector>

#include "core/learning/bootstrapped_q_learner.hpp"
#include "core/learning/bootstrapped_q_network.hpp"
#include "core/learning/decision_workspace.hpp"
#include "core/learning/mdp_agent.hpp"
#include "core/learning/mdp_exploration.hpp"
#include "core/learning/n_step.hpp"
#include "core/learning/transition.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Bootstrapped DQN: one head per episode, greedy.
struct BootstrappedHeadSample {};

/// Bootstrapped DQN's head sampling, or Bootstrapped IDS with BNL-IDS's parameters.
using BootstrappedExploration = std::variant<BootstrappedHeadSample, MdpInformationDirected>;

struct BootstrappedMdpAgentConfig {
  BootstrappedQLearnerConfig learner{};
  BootstrappedExploration exploration{BootstrappedHeadSample{}};
  int learning_starts{1000};        ///< transitions stored before the first train step, >= 1
  int train_interval{1};            ///< environment steps between train calls, >= 1
  int train_steps{1};               ///< minibatch steps per train call, >= 1
  int target_update_interval{500};  ///< environment steps between target syncs, >= 1
  int n_step{1};                    ///< n-step transitions (n_step.hpp), >= 1
};

/// Throws std::invalid_argument if a field is out of range or IDS is asked for without a C51
/// head.
void Validate(const BootstrappedMdpAgentConfig& config);

/// `base` with the variant's rule and heads: kBootDqn takes head sampling without a C51 head,
/// kBootIds takes IDS (base's MdpInformationDirected if it holds one) with a C51 head. Throws
/// std::invalid_argument for a non-bootstrapped algorithm.
BootstrappedMdpAgentConfig MakeBootstrappedMdpAgentConfig(MdpAlgorithm algorithm,
                                                          const BootstrappedMdpAgentConfig& base);

/// The Bootstrapped IDS decision at one state. values is |A| x K (column k = Q_k(x, .)),
/// distribution_variance |A| x 1 (Var Z(x, a) of the C51 head). Writes ws->mean (mu),
/// ws->zeta2 (ensemble variance) and ws->sigma2 (Eq. 12, floored) and returns
/// IdsDecide(rule.ids, mu, zeta2, sigma2, ratio). Sizes are checked (std::invalid_argument).
int BootstrappedIdsDecide(const MdpInformationDirected& rule,
                          const Eigen::Ref<const Eigen::MatrixXf>& values,
                          const Eigen::Ref<const Eigen::VectorXd>& distribution_variance,
                          DecisionWorkspace* ws, double* ratio = nullptr);

/// argmax_a of the ensemble mean (1/K) sum_k Q_k(obs, a) (lowest index on ties): the
/// evaluation rule. ws->mean holds the means afterwards.
int EnsembleGreedyAction(const BootstrappedQNetwork& network,
                         const Eigen::Ref<const Eigen::VectorXf>& obs, BootstrappedForward* f,
                         DecisionWorkspace* ws);

class BootstrappedMdpAgent {
 public:
  /// The network is drawn from init_rng, then the stream of bootstrap masks is seeded from it.
  BootstrappedMdpAgent(int obs_dim, int num_actions, const BootstrappedMdpAgentConfig& config,
                       math::Rng& init_rng);

  /// Starts an episode: Bootstrapped DQN draws its acting head from rng.
  void StartEpisode(math::Rng& rng);
  /// The action in [0, |A|) for observation obs (obs_dim; std::invalid_argument otherwise).
  /// Deterministic given the network (rng is not used; it keeps MdpAgent's signature).
  int Act(const Eigen::Ref<const Eigen::VectorXf>& obs, math::Rng& rng);
  /// Steps 1-3 of the file comment. rng draws the minibatches.
  void Observe(const Transition& t, math::Rng& rng);
  /// The episode ended (terminated or truncated): the pending n-step windows are stored.
  void EndEpisode();

  const BootstrappedQLearner& Learner() const { return learner_; }
  const BootstrappedMdpAgentConfig& Config() const { return config_; }
  /// The head Bootstrapped DQN follows this episode.
  int ActingHead() const { return acting_head_; }
  /// mu, zeta^2 and sigma^2 of the last Bootstrapped IDS decision (|A| each).
  const DecisionWorkspace& LastDecision() const { return ws_; }
  /// The last decision's greedy action (argmax of the online ensemble mean) and, for Bootstrapped
  /// IDS, the chosen action's Delta^p / I (0 for Bootstrapped DQN).
  int LastGreedy() const { return last_greedy_; }
  double LastRatio() const { return last_ratio_; }
  std::int64_t Steps() const { return steps_; }
  int NonfiniteSteps() const { return nonfinite_steps_; }

 private:
  void Store(const std::vector<Transition>& ready);

  BootstrappedMdpAgentConfig config_;
  BootstrappedQLearner learner_;
  math::Rng mask_rng_;
  NStepAccumulator n_step_;
  std::vector<Transition> ready_;
  int acting_head_{0};
  int last_greedy_{0};
  double last_ratio_{0.0};
  std::int64_t steps_{0};
  int nonfinite_steps_{0};
  // Decision buffers.
  BootstrappedForward forward_;
  Eigen::MatrixXf head_values_;
  Eigen::VectorXd distribution_variance_;
  DecisionWorkspace ws_;
};

}  // namespace swarm::core::learning
