#pragma once
/// The acting half of the BNL MDP agent (paper §V-B, §VI-D): it holds one frozen model (a
/// QPolicySnapshot: the learner's target network and, for BNL, the per-action posteriors),
/// chooses actions with an MdpExploration rule, and between two models absorbs its own
/// experience into the posteriors by rank-one updates (the paper updates the Bayesian parameters
/// every step, the network on a slower clock).
///
/// Rank-one target (paper §V-B, Fig. 1): the posterior of action a_t regresses phi(x_t) on the
/// mean of the C51 target of the n-step transition the learner stores (n_step.hpp),
/// y_t = r_t + gamma^n (1 - terminal) max_a E[Z(x_{t+n}, a)] (MeanBellmanTarget,
/// value_targets.hpp), with phi and Z from the same frozen network, so features and targets stay
/// consistent until the next model arrives. It is the target of the learner's refit
/// (q_learner.hpp): fed the transitions the learner stores, the actor holds the posteriors a
/// refit on the same network would give (while they fit in refit_samples).
///
/// One actor per robot (or per environment); everything is deterministic given the snapshot,
/// the observations and the engine passed in.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/learning/decision_workspace.hpp"
#include "core/learning/distributional_q_network.hpp"
#include "core/learning/exploration_log.hpp"
#include "core/learning/mdp_exploration.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "core/learning/transition.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// What the last Act() computed, per action (|A| x 1 each) and for the chosen action, for the
/// exploration diagnostics (exploration_log.hpp) and the replay views.
struct ActDiagnostics {
  Eigen::VectorXd value;   ///< the values the rule ranked (C51 means, or Thompson draws)
  Eigen::VectorXd zeta2;   ///< epistemic variance (Eq. 7, in the rule's scale); 0 without a rule
                           ///< that uses posteriors
  Eigen::VectorXd sigma2;  ///< Eq. 12 intrinsic variance (IDS only; else 0)
  int chosen{0};           ///< the action taken
  int greedy{0};           ///< argmax of the C51 means (the evaluation rule's action)
  double ratio{0.0};       ///< the chosen action's Delta^p / I (IDS only; else 0)
  /// b/(a-1) of the chosen action's posterior (NaN for a model without posteriors)
  double noise_variance{0.0};
  /// The rule chose another action than the greedy one.
  bool Explored() const { return chosen != greedy; }
};

class QActor {
 public:
  /// Validates the rule (std::invalid_argument).
  explicit QActor(const MdpExploration& exploration);

  /// Replaces the model. Throws std::invalid_argument if the snapshot is inconsistent, its
  /// observation size differs from an earlier one, the rule needs posteriors it lacks, or a
  /// posterior state is invalid (BayesLinReg::SetState). Strong guarantee: when it throws, the
  /// model installed before (if any) stays installed, unchanged.
  void Install(const QPolicySnapshot& snapshot);

  bool HasModel() const { return network_.has_value(); }
  /// Version of the installed model (0 without one).
  std::uint32_t Version() const { return version_; }
  int ObsDim() const { return HasModel() ? network_->ObsDim() : 0; }
  int NumActions() const { return HasModel() ? network_->NumActions() : 0; }

  /// Starts an episode: Thompson's once-per-episode weights are redrawn from rng.
  void StartEpisode(math::Rng& rng);

  /// The action in [0, |A|) for observation obs (obs_dim). Requires a model
  /// (std::logic_error). rng is used by Thompson and epsilon-greedy only.
  int Act(const Eigen::Ref<const Eigen::VectorXf>& obs, math::Rng& rng);

  /// Rank-one update of action t.action's posterior with (phi(t.obs), y_t) (file comment); t is
  /// an n-step transition (t.steps = n, t.next_obs = x_{t+n}, obs_dim). No-op for a model without
  /// posteriors. Requires a model.
  void UpdatePosterior(const Transition& t);

  /// Epistemic variance zeta^2 (Eq. 7, unit scale for greedy and epsilon-greedy, the rule's
  /// scale for IDS and Thompson) of `action` at the observation of the last Act(), whatever the
  /// rule (IDS and Thompson computed it in Act; greedy and epsilon-greedy get one O(d^2) solve
  /// here). NaN without a model or for a model without posteriors (DQN). Call it
  /// right after Act: UpdatePosterior reuses the feature buffer. Throws std::out_of_range for an
  /// action outside [0, |A|).
  double LastZeta2(int action);

  const ActDiagnostics& LastDecision() const { return last_; }
  /// The chosen action's statistics at the last Act() (exploration_log.hpp): zeta^2 where the
  /// rule uses posteriors, rho^2 and the ratio for IDS, b/(a-1) where there are posteriors; NaN
  /// otherwise.
  DecisionRecord LastRecord() const;
  /// Rank-one updates absorbed since the last Install.
  std::int64_t LocalUpdates() const { return local_updates_; }
  /// The posteriors as they are now (empty without them).
  const std::vector<math::BayesLinReg>& Posteriors() const { return posteriors_; }

 private:
  // The rule's choice at features phi; fills last_'s per-action fields.
  int Choose(const Eigen::VectorXd& phi, math::Rng& rng);
  // last_.zeta2 of every action at phi, in `scale`.
  void EpistemicVariances(const Eigen::VectorXd& phi, math::PosteriorScale scale);
  void DrawThompsonWeights(math::Rng& rng);
  // The model's full forward pass on obs into forward_, skipped when forward_ already holds
  // obs's (the n-step target's next observation is usually the next decision's observation).
  void ForwardOf(const Eigen::Ref<const Eigen::VectorXf>& obs);
  // ForwardOf, then phi_ = phi(obs).
  const Eigen::VectorXd& FeaturesOf(const Eigen::Ref<const Eigen::VectorXf>& obs);
  // phi_ = phi(obs) through the hidden layers only; forward_ is untouched.
  const Eigen::VectorXd& HiddenFeaturesOf(const Eigen::Ref<const Eigen::VectorXf>& obs);
  void CheckObservation(const Eigen::Ref<const Eigen::VectorXf>& obs) const;

  MdpExploration exploration_;
  std::optional<DistributionalQNetwork> network_;
  std::vector<math::BayesLinReg> posteriors_;
  std::uint32_t version_{0};
  std::int64_t model_transitions_{0};
  double discount_{0.99};
  std::int64_t decisions_since_install_{0};
  int decisions_since_draw_{0};
  std::int64_t local_updates_{0};
  /// d x |A|: column a is w_a - E[w_a] for a draw w_a of posterior a.
  Eigen::MatrixXd thompson_w_;
  // Buffers (sized once per model).
  QForward forward_;
  Eigen::VectorXf forward_obs_;  ///< the input forward_ holds (size 0: none under this model)
  math::MlpWorkspace<float> hidden_ws_;
  Eigen::VectorXd phi_;
  Eigen::VectorXd distribution_variance_;
  DecisionWorkspace ws_;
  ActDiagnostics last_;
};

}  // namespace swarm::core::learning
