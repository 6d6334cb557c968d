#include "idl/learning_convert.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarm::wire {

namespace learning = core::learning;
namespace math = core::math;

namespace {

// A sequence view of an owned vector (_release = false: Cyclone never frees it).
template <typename Seq, typename T>
Seq View(std::vector<T>& v) {
  return {static_cast<uint32_t>(v.size()), static_cast<uint32_t>(v.size()), v.data(), false};
}

template <typename T, typename Seq>
std::vector<T> Copy(const Seq& seq) {
  return std::vector<T>(seq._buffer, seq._buffer + seq._length);
}

}  // namespace

void PolicyMessage::Fill(const learning::QPolicySnapshot& s, std::uint32_t model_id,
                         std::uint64_t run_id) {
  layer_sizes_.assign(s.network.layer_sizes.begin(), s.network.layer_sizes.end());
  weights_ = s.network.values;
  const std::size_t n = s.posteriors.size();
  factors_.resize(n);
  phi_y_.resize(n);
  posteriors_.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    const math::BayesLinRegState& p = s.posteriors[a];
    const Eigen::Index d = p.precision_cholesky.rows();
    factors_[a].clear();
    for (Eigen::Index i = 0; i < d; ++i) {
      for (Eigen::Index j = 0; j <= i; ++j) factors_[a].push_back(p.precision_cholesky(i, j));
    }
    phi_y_[a].assign(p.phi_y.data(), p.phi_y.data() + p.phi_y.size());
    posteriors_[a].precision_cholesky = View<dds_sequence_double>(factors_[a]);
    posteriors_[a].phi_y = View<dds_sequence_double>(phi_y_[a]);
    posteriors_[a].yy = p.yy;
    posteriors_[a].count = p.count;
  }
  msg_.model_id = model_id;
  msg_.run_id = run_id;
  msg_.version = s.version;
  msg_.transitions = s.transitions;
  msg_.num_actions = s.num_actions;
  msg_.atoms = s.support.atoms;
  msg_.v_min = s.support.v_min;
  msg_.v_max = s.support.v_max;
  msg_.discount = s.discount;
  msg_.prior_lambda = s.prior.lambda_prior;
  msg_.prior_a0 = s.prior.a0;
  msg_.prior_b0 = s.prior.b0;
  msg_.layer_sizes = View<dds_sequence_long>(layer_sizes_);
  msg_.weights = View<dds_sequence_float>(weights_);
  msg_.posteriors = View<dds_sequence_swarm_wire_ActionPosterior>(posteriors_);
}

namespace {

using runfiles::DropReason;

Rejection Refuse(DropReason reason, std::string detail) { return {reason, std::move(detail)}; }

template <typename Seq>
bool AllFinite(const Seq& seq) {
  for (uint32_t i = 0; i < seq._length; ++i) {
    if (!std::isfinite(seq._buffer[i])) return false;
  }
  return true;
}

// The first problem of a wire Policy against the run's shape, if any (order: FromWire's
// comment). Every size is compared in 64 bits: wire values are untrusted.
std::optional<Rejection> PolicyProblem(const swarm_wire_Policy& m, const RunShape& shape) {
  if (m.num_actions != shape.num_actions || m.atoms != shape.atoms) {
    return Refuse(DropReason::kShape, "policy of " + std::to_string(m.num_actions) + " actions x " +
                                          std::to_string(m.atoms) + " atoms, the run has " +
                                          std::to_string(shape.num_actions) + " x " +
                                          std::to_string(shape.atoms));
  }
  const std::vector<int>& sizes = shape.layer_sizes;
  bool same_layers = m.layer_sizes._length == sizes.size();
  for (uint32_t l = 0; same_layers && l < m.layer_sizes._length; ++l) {
    same_layers = m.layer_sizes._buffer[l] == sizes[l];
  }
  if (!same_layers)
    return Refuse(DropReason::kShape, "the network's layer sizes are not the run's");
  std::int64_t params = 0;
  for (std::size_t l = 1; l < sizes.size(); ++l) {
    params += std::int64_t{sizes[l]} * sizes[l - 1] + sizes[l];
  }
  if (std::int64_t{m.weights._length} != params) {
    return Refuse(DropReason::kShape, std::to_string(m.weights._length) +
                                          " network parameters, the run's network has " +
                                          std::to_string(params));
  }
  const std::int64_t d = shape.feature_size;
  const std::int64_t posteriors = shape.bayesian ? shape.num_actions : 0;
  if (std::int64_t{m.posteriors._length} != posteriors) {
    return Refuse(DropReason::kShape, std::to_string(m.posteriors._length) +
                                          " posteriors, the run's models have " +
                                          std::to_string(posteriors));
  }
  for (uint32_t a = 0; a < m.posteriors._length; ++a) {
    const swarm_wire_ActionPosterior& p = m.posteriors._buffer[a];
    if (std::int64_t{p.precision_cholesky._length} != d * (d + 1) / 2 ||
        std::int64_t{p.phi_y._length} != d) {
      return Refuse(DropReason::kShape, "posterior " + std::to_string(a) +
                                            " does not have the feature dimension " +
                                            std::to_string(d));
    }
  }
  if (m.model_id >= static_cast<std::uint32_t>(shape.models)) {
    return Refuse(DropReason::kRange, "model id " + std::to_string(m.model_id) + ", the run has " +
                                          std::to_string(shape.models));
  }
  if (m.transitions < 0) return Refuse(DropReason::kRange, "negative transition count");
  if (!AllFinite(m.weights)) return Refuse(DropReason::kNonFinite, "non-finite network weight");
  for (double x : {m.v_min, m.v_max, m.discount}) {
    if (!std::isfinite(x)) return Refuse(DropReason::kNonFinite, "non-finite support or discount");
  }
  if (!(m.v_min < m.v_max) || !(m.discount >= 0.0 && m.discount <= 1.0)) {
    return Refuse(DropReason::kRange, "support with v_min >= v_max, or discount outside [0, 1]");
  }
  for (uint32_t a = 0; a < m.posteriors._length; ++a) {
    const swarm_wire_ActionPosterior& p = m.posteriors._buffer[a];
    const std::string which = "posterior " + std::to_string(a);
    if (!AllFinite(p.precision_cholesky) || !AllFinite(p.phi_y) || !std::isfinite(p.yy)) {
      return Refuse(DropReason::kNonFinite, which + ": non-finite factor, phi_y or y'y");
    }
    if (p.yy < 0.0 || p.count < 0) {
      return Refuse(DropReason::kRange, which + ": negative y'y or observation count");
    }
    // Row i of the packed lower factor ends at its diagonal entry, index i (i + 3) / 2.
    for (std::int64_t i = 0; i < d; ++i) {
      const double diagonal = p.precision_cholesky._buffer[i * (i + 3) / 2];
      if (!(diagonal > 0.0)) {
        return Refuse(DropReason::kNotPositiveDefinite, which + ": Cholesky diagonal entry " +
                                                            std::to_string(i) + " is " +
                                                            std::to_string(diagonal) + ", not > 0");
      }
    }
  }
  for (double x : {m.prior_lambda, m.prior_a0, m.prior_b0}) {
    if (!(std::isfinite(x) && x > 0.0)) {
      return Refuse(DropReason::kPrior,
                    "prior lambda, a0 and b0 must be > 0, got " + std::to_string(m.prior_lambda) +
                        ", " + std::to_string(m.prior_a0) + ", " + std::to_string(m.prior_b0));
    }
  }
  return std::nullopt;
}

}  // namespace

Checked<learning::QPolicySnapshot> FromWire(const swarm_wire_Policy& m, const RunShape& shape) {
  if (std::optional<Rejection> problem = PolicyProblem(m, shape)) return std::move(*problem);
  learning::QPolicySnapshot s;
  s.version = m.version;
  s.transitions = m.transitions;
  s.num_actions = m.num_actions;
  s.support = {m.atoms, m.v_min, m.v_max};
  s.discount = m.discount;
  s.network.layer_sizes = shape.layer_sizes;
  s.network.values = Copy<float>(m.weights);
  const int d = shape.feature_size;
  s.prior = {d, m.prior_lambda, m.prior_a0, m.prior_b0};
  for (uint32_t a = 0; a < m.posteriors._length; ++a) {
    const swarm_wire_ActionPosterior& w = m.posteriors._buffer[a];
    math::BayesLinRegState p;
    p.precision_cholesky = Eigen::MatrixXd::Zero(d, d);
    std::size_t k = 0;
    for (int i = 0; i < d; ++i) {
      for (int j = 0; j <= i; ++j) p.precision_cholesky(i, j) = w.precision_cholesky._buffer[k++];
    }
    p.phi_y = Eigen::Map<const Eigen::VectorXd>(w.phi_y._buffer, d);
    p.yy = w.yy;
    p.count = w.count;
    s.posteriors.push_back(std::move(p));
  }
  // What the checks above cover, the snapshot's own invariants restate; a mismatch between the
  // two would be a bug here, refused rather than thrown below the edge.
  try {
    learning::Validate(s);
  } catch (const std::invalid_argument& e) {
    return Rejection{DropReason::kShape, e.what()};
  }
  return s;
}

void ExperienceMessage::Fill(const core::formation::ExperienceBatch& b, std::uint64_t run_id) {
  const std::size_t n = b.transitions.size();
  obs_.resize(n);
  next_obs_.resize(n);
  transitions_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const learning::Transition& t = b.transitions[i];
    obs_[i].assign(t.obs.data(), t.obs.data() + t.obs.size());
    next_obs_[i].assign(t.next_obs.data(), t.next_obs.data() + t.next_obs.size());
    transitions_[i].obs = View<dds_sequence_float>(obs_[i]);
    transitions_[i].action = t.action;
    transitions_[i].reward = t.reward;
    transitions_[i].next_obs = View<dds_sequence_float>(next_obs_[i]);
    transitions_[i].terminal = t.terminal;
  }
  msg_.robot_id = static_cast<uint32_t>(b.robot_id);
  msg_.run_id = run_id;
  msg_.episode = b.episode;
  msg_.batch_index = b.sequence;
  msg_.source = b.source;
  msg_.last_of_episode = b.last_of_episode;
  msg_.policy_version = b.policy_version;
  msg_.transitions = View<dds_sequence_swarm_wire_Transition>(transitions_);
}

Checked<core::formation::ExperienceBatch> FromWire(const swarm_wire_Experience& m,
                                                   const RunShape& shape) {
  if (m.robot_id >= static_cast<std::uint32_t>(shape.robots) || m.episode < 0 ||
      m.episode >= shape.episodes || m.batch_index < 0) {
    return Refuse(DropReason::kRange, "robot " + std::to_string(m.robot_id) + ", episode " +
                                          std::to_string(m.episode) + ", batch " +
                                          std::to_string(m.batch_index) + " outside the run's " +
                                          std::to_string(shape.robots) + " robots and " +
                                          std::to_string(shape.episodes) + " episodes");
  }
  const auto obs_size = static_cast<std::uint32_t>(shape.observation_size);
  for (uint32_t i = 0; i < m.transitions._length; ++i) {
    const swarm_wire_Transition& w = m.transitions._buffer[i];
    if (w.obs._length != obs_size || w.next_obs._length != obs_size) {
      return Refuse(DropReason::kShape,
                    "transition " + std::to_string(i) + " has observations of " +
                        std::to_string(w.obs._length) + "/" + std::to_string(w.next_obs._length) +
                        " values, the run's have " + std::to_string(obs_size));
    }
    if (w.action < 0 || w.action >= shape.num_actions) {
      return Refuse(DropReason::kRange, "transition " + std::to_string(i) + " has action " +
                                            std::to_string(w.action) + ", the run has " +
                                            std::to_string(shape.num_actions));
    }
    if (!AllFinite(w.obs) || !AllFinite(w.next_obs) || !std::isfinite(w.reward)) {
      return Refuse(DropReason::kNonFinite, "non-finite value in transition " + std::to_string(i));
    }
  }
  core::formation::ExperienceBatch b;
  b.robot_id = static_cast<int>(m.robot_id);
  b.episode = m.episode;
  b.sequence = m.batch_index;
  b.source = m.source;
  b.last_of_episode = m.last_of_episode;
  b.policy_version = m.policy_version;
  for (uint32_t i = 0; i < m.transitions._length; ++i) {
    const swarm_wire_Transition& w = m.transitions._buffer[i];
    learning::Transition t;
    t.obs = Eigen::Map<const Eigen::VectorXf>(w.obs._buffer, w.obs._length);
    t.next_obs = Eigen::Map<const Eigen::VectorXf>(w.next_obs._buffer, w.next_obs._length);
    t.action = w.action;
    t.reward = w.reward;
    t.terminal = w.terminal;
    b.transitions.push_back(std::move(t));
  }
  return b;
}

}  // namespace swarm::wire
