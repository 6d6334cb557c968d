#include "core/learning/q_actor.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/learning/epsilon_greedy.hpp"
#include "core/learning/value_targets.hpp"

namespace swarm::core::learning {
namespace {

const MdpExploration& Validated(const MdpExploration& rule) {
  Validate(rule);
  return rule;
}

}  // namespace

QActor::QActor(const MdpExploration& exploration) : exploration_(Validated(exploration)) {}

void QActor::Install(const QPolicySnapshot& snapshot) {
  Validate(snapshot);
  if (HasModel() && snapshot.ObsDim() != network_->ObsDim()) {
    throw std::invalid_argument("QActor::Install: model observation size " +
                                std::to_string(snapshot.ObsDim()) + " differs from " +
                                std::to_string(network_->ObsDim()));
  }
  if (NeedsPosteriors(exploration_) && !snapshot.Bayesian()) {
    throw std::invalid_argument(
        "QActor::Install: the exploration rule needs per-action posteriors; the model has none");
  }
  // Everything that can throw is built aside first; the model is replaced only once all of it
  // succeeded (strong guarantee: a failed Install leaves the old model acting).
  DistributionalQNetwork network(snapshot.network, snapshot.num_actions, snapshot.support);
  std::vector<math::BayesLinReg> posteriors;
  posteriors.reserve(snapshot.posteriors.size());
  for (const math::BayesLinRegState& state : snapshot.posteriors) {
    posteriors.emplace_back(snapshot.prior);
    posteriors.back().SetState(state);
  }
  const auto actions = static_cast<Eigen::Index>(snapshot.num_actions);
  ActDiagnostics last;
  last.value = Eigen::VectorXd::Zero(actions);
  last.zeta2 = Eigen::VectorXd::Zero(actions);
  last.sigma2 = Eigen::VectorXd::Zero(actions);
  network_.emplace(std::move(network));
  posteriors_ = std::move(posteriors);
  last_ = std::move(last);
  version_ = snapshot.version;
  model_transitions_ = snapshot.transitions;
  discount_ = snapshot.discount;
  decisions_since_install_ = 0;
  local_updates_ = 0;
  forward_obs_.resize(0);  // forward_ belongs to the old network
  // A new model invalidates the Thompson draw; it is made at the next decision.
  thompson_w_.resize(0, 0);
}

void QActor::StartEpisode(math::Rng& rng) {
  if (HasModel() && std::holds_alternative<MdpThompson>(exploration_)) DrawThompsonWeights(rng);
}

void QActor::DrawThompsonWeights(math::Rng& rng) {
  const math::PosteriorScale scale = std::get<MdpThompson>(exploration_).scale;
  const int d = network_->FeatureDim();
  thompson_w_.resize(d, static_cast<Eigen::Index>(posteriors_.size()));
  Eigen::VectorXd& w = ws_.solve;  // sized once: a draw allocates nothing after the first
  for (std::size_t a = 0; a < posteriors_.size(); ++a) {
    posteriors_[a].SampleWeights(rng, scale, &w);
    thompson_w_.col(static_cast<Eigen::Index>(a)) = w - posteriors_[a].Mean();
  }
  decisions_since_draw_ = 0;
}

void QActor::CheckObservation(const Eigen::Ref<const Eigen::VectorXf>& obs) const {
  if (obs.size() != network_->ObsDim()) {
    throw std::invalid_argument("QActor: observation has " + std::to_string(obs.size()) +
                                " values, the model expects " +
                                std::to_string(network_->ObsDim()));
  }
}

void QActor::ForwardOf(const Eigen::Ref<const Eigen::VectorXf>& obs) {
  CheckObservation(obs);
  // The same input bytes through the same frozen network give the same outputs bit for bit
  // (bytes, not ==: -0 == +0).
  if (forward_obs_.size() == obs.size() &&
      std::memcmp(forward_obs_.data(), obs.data(), sizeof(float) * obs.size()) == 0) {
    return;
  }
  network_->Forward(obs, &forward_);
  forward_obs_ = obs;
}

const Eigen::VectorXd& QActor::FeaturesOf(const Eigen::Ref<const Eigen::VectorXf>& obs) {
  ForwardOf(obs);
  phi_ = forward_.Features().col(0).cast<double>();
  return phi_;
}

const Eigen::VectorXd& QActor::HiddenFeaturesOf(const Eigen::Ref<const Eigen::VectorXf>& obs) {
  CheckObservation(obs);
  network_->Net().ForwardFeatures(obs, &hidden_ws_);
  phi_ = hidden_ws_.Features().col(0).cast<double>();
  return phi_;
}

int QActor::Act(const Eigen::Ref<const Eigen::VectorXf>& obs, math::Rng& rng) {
  if (!HasModel()) throw std::logic_error("QActor::Act: no model installed");
  const Eigen::VectorXd& phi = FeaturesOf(obs);
  ++decisions_since_install_;
  // mu_a(x): the C51 means (mdp_exploration.hpp, "Decision").
  last_.value = forward_.means.col(0);
  last_.greedy = GreedyIndex(last_.value);
  last_.ratio = 0.0;
  last_.zeta2.setZero();
  last_.sigma2.setZero();
  last_.chosen = Choose(phi, rng);
  last_.noise_variance = std::numeric_limits<double>::quiet_NaN();
  if (!posteriors_.empty()) {
    const math::BayesLinReg& chosen = posteriors_[static_cast<std::size_t>(last_.chosen)];
    if (chosen.A() > 1.0) last_.noise_variance = chosen.NoiseVariance();
  }
  return last_.chosen;
}

int QActor::Choose(const Eigen::VectorXd& phi, math::Rng& rng) {
  const int actions = network_->NumActions();
  if (const auto* ids = std::get_if<MdpInformationDirected>(&exploration_)) {
    EpistemicVariances(phi, ids->ids.scale);
    const int atoms = network_->Support().atoms;
    distribution_variance_.resize(actions);
    for (int a = 0; a < actions; ++a) {
      distribution_variance_[a] = math::CategoricalVariance(
          network_->Support(), DistributionalQNetwork::Probs(forward_, atoms, a, 0));
    }
    IntrinsicVariance(distribution_variance_, last_.zeta2, ids->intrinsic_floor, &last_.sigma2);
    return IdsDecide(ids->ids, last_.value, last_.zeta2, last_.sigma2, &last_.ratio);  // Eq. 9-11
  }
  if (const auto* ts = std::get_if<MdpThompson>(&exploration_)) {
    EpistemicVariances(phi, ts->scale);
    if (thompson_w_.cols() != actions ||
        (ts->resample_interval > 0 && decisions_since_draw_ >= ts->resample_interval)) {
      DrawThompsonWeights(rng);
    }
    ++decisions_since_draw_;
    last_.value += thompson_w_.transpose() * phi;
    return GreedyIndex(last_.value);
  }
  if (const auto* eps = std::get_if<MdpEpsilonGreedy>(&exploration_)) {
    const double epsilon = EpsilonAt(*eps, model_transitions_ + decisions_since_install_);
    return EpsilonGreedyChoose(EpsilonGreedy{epsilon}, last_.value, rng);
  }
  return last_.greedy;
}

void QActor::EpistemicVariances(const Eigen::VectorXd& phi, math::PosteriorScale scale) {
  math::BayesLinReg::PredictEach(posteriors_, phi, scale, nullptr, &last_.zeta2, &ws_.solves);
}

DecisionRecord QActor::LastRecord() const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto a = static_cast<Eigen::Index>(last_.chosen);
  const bool ids = std::holds_alternative<MdpInformationDirected>(exploration_);
  return {last_.Explored(), NeedsPosteriors(exploration_) ? last_.zeta2[a] : kNaN,
          ids ? last_.sigma2[a] : kNaN, last_.noise_variance, ids ? last_.ratio : kNaN};
}

double QActor::LastZeta2(int action) {
  if (!HasModel() || posteriors_.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (action < 0 || action >= network_->NumActions()) {
    throw std::out_of_range("QActor::LastZeta2: action out of range");
  }
  if (NeedsPosteriors(exploration_)) return last_.zeta2[action];
  double unused_mean = 0.0;
  double zeta2 = 0.0;
  posteriors_[static_cast<std::size_t>(action)].Predict(phi_, math::PosteriorScale::kUnit,
                                                        &unused_mean, &zeta2, &ws_.solve);
  return zeta2;
}

void QActor::UpdatePosterior(const Transition& t) {
  if (!HasModel()) throw std::logic_error("QActor::UpdatePosterior: no model installed");
  if (posteriors_.empty()) return;
  if (t.action < 0 || t.action >= network_->NumActions()) {
    throw std::invalid_argument("QActor::UpdatePosterior: action out of range");
  }
  // The refit's target (value_targets.hpp) under the same frozen network, so the rank-one and
  // the refit posteriors of the same transitions agree.
  // phi(x_t) first, then the full pass on x_{t+n}, which stays in forward_ for the next Act.
  const Eigen::VectorXd& phi = HiddenFeaturesOf(t.obs);
  ForwardOf(t.next_obs);
  const double y = MeanBellmanTarget(t.reward, BootstrapDiscount(discount_, t.steps, t.terminal),
                                     forward_.means.col(0));
  posteriors_[static_cast<std::size_t>(t.action)].Update(phi, y);
  ++local_updates_;
}

}  // namespace swarm::core::learning
