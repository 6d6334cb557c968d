#include "core/learning/mdp_agent.hpp"

#include <stdexcept>
#include <string>

namespace swarm::core::learning {
namespace {

const MdpAgentConfig& Validated(const MdpAgentConfig& c) {
  Validate(c);
  return c;
}

}  // namespace

std::optional<MdpAlgorithm> ParseMdpAlgorithm(std::string_view name) {
  if (name == "bnl-ids") return MdpAlgorithm::kBnlIds;
  if (name == "bnl-ts") return MdpAlgorithm::kBnlTs;
  if (name == "dqn") return MdpAlgorithm::kDqn;
  if (name == "boot-dqn") return MdpAlgorithm::kBootDqn;
  if (name == "boot-ids") return MdpAlgorithm::kBootIds;
  return std::nullopt;
}

std::string_view MdpAlgorithmName(MdpAlgorithm algorithm) {
  switch (algorithm) {
    case MdpAlgorithm::kBnlIds:
      return "bnl-ids";
    case MdpAlgorithm::kBnlTs:
      return "bnl-ts";
    case MdpAlgorithm::kDqn:
      return "dqn";
    case MdpAlgorithm::kBootDqn:
      return "boot-dqn";
    case MdpAlgorithm::kBootIds:
      return "boot-ids";
  }
  return "bnl-ids";
}

std::string_view MdpAlgorithmNames() { return "bnl-ids, bnl-ts, dqn, boot-dqn, boot-ids"; }

bool IsBootstrapped(MdpAlgorithm algorithm) {
  return algorithm == MdpAlgorithm::kBootDqn || algorithm == MdpAlgorithm::kBootIds;
}

void Validate(const MdpAgentConfig& c) {
  Validate(c.learner);
  Validate(c.exploration);
  if (c.learning_starts < 1 || c.train_interval < 1 || c.train_steps < 1 ||
      c.target_update_interval < 1 || c.n_step < 1) {
    throw std::invalid_argument(
        "MdpAgentConfig: learning_starts, train_interval, train_steps, "
        "target_update_interval and n_step must be >= 1");
  }
  if (NeedsPosteriors(c.exploration) && !c.learner.bayesian) {
    throw std::invalid_argument(
        "MdpAgentConfig: the exploration rule needs posteriors but the learner is not Bayesian");
  }
}

MdpAgentConfig MakeMdpAgentConfig(MdpAlgorithm algorithm, const MdpAgentConfig& base,
                                  const MdpEpsilonGreedy& epsilon) {
  MdpAgentConfig c = base;
  switch (algorithm) {
    case MdpAlgorithm::kBnlIds:
      c.learner.bayesian = true;
      if (!std::holds_alternative<MdpInformationDirected>(c.exploration)) {
        c.exploration = MdpInformationDirected{};
      }
      break;
    case MdpAlgorithm::kBnlTs:
      c.learner.bayesian = true;
      if (!std::holds_alternative<MdpThompson>(c.exploration)) c.exploration = MdpThompson{};
      break;
    case MdpAlgorithm::kDqn:
      c.learner.bayesian = false;
      c.exploration = epsilon;
      break;
    case MdpAlgorithm::kBootDqn:
    case MdpAlgorithm::kBootIds:
      throw std::invalid_argument(
          "MakeMdpAgentConfig: " + std::string(MdpAlgorithmName(algorithm)) +
          " is a bootstrapped algorithm (MakeBootstrappedMdpAgentConfig)");
  }
  return c;
}

MdpGreedy EvaluationRule() { return MdpGreedy{}; }

MdpAgent::MdpAgent(int obs_dim, int num_actions, const MdpAgentConfig& config,
                   math::Rng& init_rng)
    : config_(Validated(config)),
      learner_(obs_dim, num_actions, config.learner, init_rng),
      actor_(config.exploration),
      n_step_(config.n_step, config.learner.discount) {
  actor_.Install(learner_.Latest());
}

void MdpAgent::EndEpisode() {
  ready_.clear();
  n_step_.Flush(&ready_);
  Absorb();
}

void MdpAgent::Absorb() {
  for (const Transition& r : ready_) {
    learner_.Add(r);
    if (config_.local_posterior_updates) actor_.UpdatePosterior(r);
  }
}

void MdpAgent::Observe(const Transition& t, math::Rng& rng) {
  ready_.clear();
  n_step_.Push(t, &ready_);
  Absorb();
  ++steps_;
  if (learner_.Replay().TotalAdded() >= config_.learning_starts &&
      steps_ % config_.train_interval == 0) {
    Train(config_.train_steps, rng);
  }
  if (steps_ % config_.target_update_interval == 0) Publish();
}

void MdpAgent::Train(int steps, math::Rng& rng) {
  nonfinite_steps_ += learner_.Train(steps, rng).nonfinite_steps;
}

void MdpAgent::Publish() { actor_.Install(learner_.Publish()); }

}  // namespace swarm::core::learning
