#include "core/learning/bootstrapped_mdp_agent.hpp"

#include <random>
#include <stdexcept>
#include <string>

#include "core/learning/ids.hpp"
#include "core/learning/value_targets.hpp"

namespace swarm::core::learning {
namespace {

const BootstrappedMdpAgentConfig& Validated(const BootstrappedMdpAgentConfig& c) {
  Validate(c);
  return c;
}

void CheckObs(const BootstrappedQNetwork& network, const Eigen::Ref<const Eigen::VectorXf>& obs) {
  if (obs.size() != network.ObsDim()) {
    throw std::invalid_argument("BootstrappedMdpAgent: observation has " +
                                std::to_string(obs.size()) + " values, the network expects " +
                                std::to_string(network.ObsDim()));
  }
}

}  // namespace

void Validate(const BootstrappedMdpAgentConfig& c) {
  Validate(c.learner);
  if (const auto* ids = std::get_if<MdpInformationDirected>(&c.exploration)) {
    Validate(MdpExploration{*ids});
    if (!c.learner.network.distributional_head) {
      throw std::invalid_argument(
          "BootstrappedMdpAgentConfig: Bootstrapped IDS needs the C51 head "
          "(network.distributional_head)");
    }
  }
  if (c.learning_starts < 1 || c.train_interval < 1 || c.train_steps < 1 ||
      c.target_update_interval < 1 || c.n_step < 1) {
    throw std::invalid_argument(
        "BootstrappedMdpAgentConfig: learning_starts, train_interval, train_steps, "
        "target_update_interval and n_step must be >= 1");
  }
}

BootstrappedMdpAgentConfig MakeBootstrappedMdpAgentConfig(MdpAlgorithm algorithm,
                                                          const BootstrappedMdpAgentConfig& base) {
  BootstrappedMdpAgentConfig c = base;
  switch (algorithm) {
    case MdpAlgorithm::kBootDqn:
      c.exploration = BootstrappedHeadSample{};
      c.learner.network.distributional_head = false;
      return c;
    case MdpAlgorithm::kBootIds:
      if (!std::holds_alternative<MdpInformationDirected>(c.exploration)) {
        c.exploration = MdpInformationDirected{};
      }
      c.learner.network.distributional_head = true;
      return c;
    case MdpAlgorithm::kBnlIds:
    case MdpAlgorithm::kBnlTs:
    case MdpAlgorithm::kDqn:
      break;
  }
  throw std::invalid_argument(
      "MakeBootstrappedMdpAgentConfig: " + std::string(MdpAlgorithmName(algorithm)) +
      " is not a bootstrapped algorithm");
}

int BootstrappedIdsDecide(const MdpInformationDirected& rule,
                          const Eigen::Ref<const Eigen::MatrixXf>& values,
                          const Eigen::Ref<const Eigen::VectorXd>& distribution_variance,
                          DecisionWorkspace* ws, double* ratio) {
  if (values.rows() != distribution_variance.size()) {
    throw std::invalid_argument(
        "BootstrappedIdsDecide: head values and return variances differ in |A|");
  }
  EnsembleStatistics(values, &ws->mean, &ws->zeta2);
  IntrinsicVariance(distribution_variance, ws->zeta2, rule.intrinsic_floor, &ws->sigma2);  // Eq. 12
  return IdsDecide(rule.ids, ws->mean, ws->zeta2, ws->sigma2, ratio);  // Eq. 9-11
}

int EnsembleGreedyAction(const BootstrappedQNetwork& network,
                         const Eigen::Ref<const Eigen::VectorXf>& obs, BootstrappedForward* f,
                         DecisionWorkspace* ws) {
  CheckObs(network, obs);
  network.Forward(obs, f);
  ws->mean.setZero(network.NumActions());
  for (int k = 0; k < network.NumHeads(); ++k) ws->mean += f->HeadValues(k, 0).cast<double>();
  ws->mean /= network.NumHeads();
  return GreedyIndex(ws->mean);
}

BootstrappedMdpAgent::BootstrappedMdpAgent(int obs_dim, int num_actions,
                                           const BootstrappedMdpAgentConfig& config,
                                           math::Rng& init_rng)
    : config_(Validated(config)),
      learner_(obs_dim, num_actions, config.learner, init_rng),
      mask_rng_(init_rng()),
      n_step_(config.n_step, config.learner.discount) {}

void BootstrappedMdpAgent::StartEpisode(math::Rng& rng) {
  if (std::holds_alternative<BootstrappedHeadSample>(config_.exploration)) {
    acting_head_ = std::uniform_int_distribution<int>(0, learner_.NumHeads() - 1)(rng);
  }
}

int BootstrappedMdpAgent::Act(const Eigen::Ref<const Eigen::VectorXf>& obs, math::Rng& /*rng*/) {
  const BootstrappedQNetwork& network = learner_.Online();
  CheckObs(network, obs);
  network.Forward(obs, &forward_);
  if (const auto* ids = std::get_if<MdpInformationDirected>(&config_.exploration)) {
    GatherHeadValues(forward_, 0, &head_values_);
    distribution_variance_.resize(network.NumActions());
    for (int a = 0; a < network.NumActions(); ++a) {
      distribution_variance_[a] =
          math::CategoricalVariance(network.Support(), network.Probs(forward_, a, 0));
    }
    const int chosen =
        BootstrappedIdsDecide(*ids, head_values_, distribution_variance_, &ws_, &last_ratio_);
    last_greedy_ = GreedyIndex(ws_.mean);  // the ensemble mean
    return chosen;
  }
  GatherHeadValues(forward_, 0, &head_values_);
  EnsembleStatistics(head_values_, &ws_.mean, &ws_.zeta2);
  last_greedy_ = GreedyIndex(ws_.mean);  // the ensemble mean
  ws_.value = forward_.HeadValues(acting_head_, 0).cast<double>();
  return GreedyIndex(ws_.value);
}

void BootstrappedMdpAgent::Store(const std::vector<Transition>& ready) {
  for (const Transition& r : ready) learner_.Add(r, mask_rng_);
}

void BootstrappedMdpAgent::EndEpisode() {
  ready_.clear();
  n_step_.Flush(&ready_);
  Store(ready_);
}

void BootstrappedMdpAgent::Observe(const Transition& t, math::Rng& rng) {
  ready_.clear();
  n_step_.Push(t, &ready_);
  Store(ready_);
  ++steps_;
  if (learner_.Replay().TotalAdded() >= config_.learning_starts &&
      steps_ % config_.train_interval == 0) {
    nonfinite_steps_ += learner_.Train(config_.train_steps, rng).nonfinite_steps;
  }
  if (steps_ % config_.target_update_interval == 0) learner_.SyncTarget();
}

}  // namespace swarm::core::learning
