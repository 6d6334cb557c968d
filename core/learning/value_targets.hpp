#pragma once
/// The value rules of the MDP agents, as pure functions with one definition each: the bootstrap
/// discount of an n-step transition, the greedy action, the mean Bellman target the posteriors
/// regress on, and the C51 target and loss (paper §III-D and §V-B, Eq. 5-6; Bellemare, Dabney,
/// Munos 2017, Algorithm 1). QLearner (training and posterior refit), BootstrappedQLearner and
/// QActor's rank-one updates all call them, so the actors and the learner regress on the same
/// targets.
///
/// Notation: a transition (x, a, r, x', terminal) spans n = `steps` >= 1 environment steps
/// (n_step.hpp); r is then the discounted sum of its n rewards and the target bootstraps from x'
/// with gamma^n. Rewards, values and targets are in the task's return units.

#include <Eigen/Core>

#include "core/math/categorical.hpp"

namespace swarm::core::learning {

/// The factor of the bootstrapped value in a Bellman target: gamma^steps, or 0 if the transition
/// is terminal (x' has value 0). gamma in [0, 1], steps >= 1 (not checked).
double BootstrapDiscount(double gamma, int steps, bool terminal);

/// argmax_a values[a] of a non-empty |A| x 1 vector, the lowest index on ties: the greedy action.
int GreedyIndex(const Eigen::Ref<const Eigen::VectorXd>& values);

/// The mean Bellman target y = r + bootstrap_discount * max_a next_values[a] (paper §V-B: the
/// mean of the C51 target of Eq. 5, a' greedy). next_values (|A| x 1, |A| >= 1) are the values of
/// x' under the network that gives the features: its C51 means E[Z(x', a)], or one Q-head's
/// values. bootstrap_discount comes from BootstrapDiscount; with 0 the target is r (for finite
/// next_values).
double MeanBellmanTarget(double reward, double bootstrap_discount,
                         const Eigen::Ref<const Eigen::VectorXd>& next_values);

/// One transition's C51 loss (K = support.atoms):
///   Eq. 5:  m = Phi(r + bootstrap_discount * Z(x', a')), the next-state distribution p_next of
///           the greedy action a' (K x 1) moved atom by atom and projected onto the support
///           (math::ProjectBellmanTarget, Bellemare et al. 2017, Algorithm 1);
///   Eq. 6:  L = -sum_i m_i log softmax(logits)_i, the cross-entropy of the taken action's
///           distribution (logits: its K x 1 block of the online network's output).
/// Writes m into *target and dL/dlogits = softmax(logits) - m into *grad (both K x 1, resized
/// only if their size differs, so reused buffers never allocate). Returns L [nats]. Throws
/// std::invalid_argument if p_next or logits is not K x 1, or reward or bootstrap_discount is
/// not finite or the discount is negative.
float C51Loss(const math::CategoricalSupport& support, double reward, double bootstrap_discount,
              const Eigen::Ref<const Eigen::VectorXf>& p_next,
              const Eigen::Ref<const Eigen::VectorXf>& logits, Eigen::VectorXf* target,
              Eigen::VectorXf* grad);

}  // namespace swarm::core::learning
