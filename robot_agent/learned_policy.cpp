#include "robot_agent/learned_policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/formation/learning_setup.hpp"
#include "core/formation/lookahead_planner.hpp"
#include "core/formation/safety_shield.hpp"
#include "core/formation/shield_anneal.hpp"

namespace swarm::robot_agent {

namespace cc = core::control;
namespace cf = core::formation;
namespace learning = core::learning;

namespace {

learning::MdpExploration RuleFor(const core::config::RunConfig& c, core::config::PolicyKind kind,
                                 bool frozen) {
  if (frozen) return cf::MakeEvaluationRule(kind);
  return cf::MakeExploration(kind, c.learning);
}

}  // namespace

LearnedPolicy::LearnedPolicy(const core::config::RunConfig& config, core::config::PolicyKind kind,
                             bool frozen)
    : observation_(cf::MakeObservationConfig(config.learning)),
      actions_(config.scenario.actions),
      collision_reward_(config.learning.collision_reward),
      correction_cost_(config.learning.correction_cost),
      formation_cost_(config.learning.formation_cost),
      proximity_cost_(config.learning.proximity_cost),
      proximity_margin_m_(config.learning.proximity_margin_m),
      threat_gate_(config.learning.threat_gate, config.scenario.dt_s),
      safety_shield_(config.learning.safety_shield),
      epistemic_gate_(config.learning.epistemic_gate),
      v_max_mps_(config.scenario.unicycle.v_max_mps),
      frozen_(frozen),
      veto_counterfactuals_(!frozen && config.learning.veto_counterfactuals),
      veto_counterfactual_within_s_(config.learning.veto_counterfactual_within_s),
      shield_anneal_(frozen ? core::config::ShieldAnnealConfig{} : config.learning.shield_anneal),
      seed_(config.run.seed),
      local_updates_(!frozen && config.learning.local_posterior_updates),
      actor_(RuleFor(config, kind, frozen)),
      n_step_(config.learning.n_step, config.learning.discount) {
  for (int a = 0; a < actions_.Size(); ++a) {
    max_dv_mps_ = std::max(max_dv_mps_, std::abs(actions_.Correction(a).v_mps));
    max_dpsi_rad_ = std::max(max_dpsi_rad_, std::abs(actions_.Correction(a).dpsi_rad));
  }
}

double LearnedPolicy::FormationError(const cf::ScenarioLayout& layout, const cf::WorldSnapshot& s,
                                     int robot_id) {
  const cf::RobotLayout& me = layout.robots[static_cast<std::size_t>(robot_id)];
  if (me.in_neighbours.empty()) return 0.0;
  const Eigen::Vector2d& p = s.bodies[static_cast<std::size_t>(robot_id)].p_m;
  double sum = 0.0;
  for (const cf::InNeighbour& n : me.in_neighbours) {
    sum += ((p - s.bodies[static_cast<std::size_t>(n.robot_id)].p_m) - n.d_m).norm();
  }
  return sum / static_cast<double>(me.in_neighbours.size());
}

double LearnedPolicy::Proximity(const cf::WorldSnapshot& s, int robot_id) const {
  const cf::BodyState& me = s.bodies[static_cast<std::size_t>(robot_id)];
  double clearance = proximity_margin_m_;
  for (const cf::BodyState& b : s.bodies) {
    if (b.id != robot_id) {
      clearance = std::min(clearance, (b.p_m - me.p_m).norm() - me.radius_m - b.radius_m);
    }
  }
  return std::clamp(1.0 - clearance / proximity_margin_m_, 0.0, 1.0);
}

double LearnedPolicy::CorrectionSize(int action) const {
  const core::control::UnicycleCommand c = actions_.Correction(action);
  const double dv = max_dv_mps_ > 0.0 ? std::abs(c.v_mps) / max_dv_mps_ : 0.0;
  const double dpsi = max_dpsi_rad_ > 0.0 ? std::abs(c.dpsi_rad) / max_dpsi_rad_ : 0.0;
  return 0.5 * (dv + dpsi);
}

void LearnedPolicy::Install(const learning::QPolicySnapshot& snapshot) {
  if (snapshot.ObsDim() != cf::ObservationSize(observation_) ||
      snapshot.num_actions != actions_.Size()) {
    throw std::invalid_argument(
        "LearnedPolicy: the model takes " + std::to_string(snapshot.ObsDim()) +
        " observation values and " + std::to_string(snapshot.num_actions) +
        " actions; this scenario has " + std::to_string(cf::ObservationSize(observation_)) +
        " and " + std::to_string(actions_.Size()));
  }
  actor_.Install(snapshot);
}

void LearnedPolicy::Complete(const PolicyInput& input) {
  if (!pending_) return;
  const cf::WorldSnapshot& s = input.snapshot;
  if (s.episode != pending_episode_ || s.tick != pending_tick_ + 1) {
    // The next snapshot of that decision was missed (a stall or a restart): nothing to learn.
    ++stats_.dropped_transitions;
    pending_.reset();
    return;
  }
  const cf::RobotStatus& status = s.robots[static_cast<std::size_t>(input.robot_id)];
  learning::Transition& t = *pending_;
  t.reward = (status.collided ? collision_reward_ : status.reward) -
             correction_cost_ * CorrectionSize(t.action) -
             formation_cost_ * FormationError(input.layout, s, input.robot_id) -
             proximity_cost_ * Proximity(s, input.robot_id);
  t.terminal = status.collided || status.at_goal;
  cf::BuildObservation(observation_, input.layout, v_max_mps_, s, input.robot_id,
                       input.consensus, &t.next_obs);
  ready_.clear();
  n_step_.Push(t, &ready_);
  Absorb(ready_);
  outbox_.push_back(std::move(t));
  ++stats_.transitions;
  pending_.reset();
}

PolicyDecision LearnedPolicy::Decide(const PolicyInput& input, core::math::Rng& rng) {
  const cf::WorldSnapshot& s = input.snapshot;
  if (!frozen_) Complete(input);
  if (s.episode != episode_) {
    episode_ = s.episode;
    pending_.reset();
    FlushNStep();  // a no-op unless the last episode's final snapshot was missed
    actor_.StartEpisode(rng);
    shield_applies_ = cf::ShieldAppliesInEpisode(shield_anneal_, seed_, s.episode);
  }
  PolicyDecision d;
  d.policy_version = actor_.Version();
  d.action_index = actions_.NeutralIndex();
  d.correction = actions_.Correction(d.action_index);
  if (s.robots[static_cast<std::size_t>(input.robot_id)].done) return d;  // arrived: hold still
  if (!actor_.HasModel()) {
    ++stats_.neutral_without_model;
    return d;
  }
  cf::BuildObservation(observation_, input.layout, v_max_mps_, s, input.robot_id, input.consensus,
                       &obs_);
  if (!threat_gate_.Open(s, input.robot_id)) {
    // Gate closed: the zero correction (checked to exist by the config), zeta stays NaN.
    ++stats_.gate_closed;
  } else {
    const int chosen = actor_.Act(obs_, rng);
    core::config::SafetyShieldConfig shield = safety_shield_;
    shield.enabled = shield.enabled && shield_applies_;  // learning.shield_anneal
    // Teammates at the commands they will send this tick (core/formation/safety_shield.hpp).
    std::optional<cf::BodyForecast> forecast;
    if (shield.enabled || epistemic_gate_.enabled) {
      forecast = cf::ForecastBodies(input.scenario, input.layout, s, input.robot_id, actions_);
    }
    const cf::ShieldChoice shielded =
        cf::ShieldAction(shield, s, input.robot_id, input.scenario.unicycle,
                         input.consensus, actions_, actor_.LastDecision().value, chosen,
                         forecast ? &*forecast : nullptr);
    if (shielded.vetoed) {
      ++stats_.shield_vetoes;
      if (veto_counterfactuals_ && shielded.chosen_collision_s < veto_counterfactual_within_s_) {
        RecordCounterfactual(chosen);
      }
    }
    d.action_index = shielded.action;
    d.correction = actions_.Correction(d.action_index);
    // Before Complete() of the next tick updates the posterior: zeta as the decision saw it.
    // NaN (a model without posteriors) stays NaN.
    const double zeta2 = actor_.LastZeta2(d.action_index);
    d.zeta = std::isnan(zeta2) ? zeta2 : std::sqrt(std::max(0.0, zeta2));
    if (epistemic_gate_.enabled && frozen_ && !std::isnan(d.zeta)) {
      d.epistemic_gate = d.zeta > epistemic_gate_.zeta_threshold ? 1 : 0;
      if (d.epistemic_gate == 1) HandOver(input, *forecast, rng, &d);
    }
    const learning::DecisionRecord record = actor_.LastRecord();
    d.explored = record.explored ? 1 : 0;
    d.rho2 = record.rho2;
    d.noise_variance = record.noise_variance;
    d.ratio = record.ratio;
    ++stats_.decisions;
  }
  if (!frozen_) {
    learning::Transition t;
    t.obs = obs_;
    t.action = d.action_index;
    pending_ = std::move(t);
    pending_episode_ = s.episode;
    pending_tick_ = s.tick;
  }
  return d;
}

void LearnedPolicy::HandOver(const PolicyInput& input, const cf::BodyForecast& forecast,
                             core::math::Rng& rng, PolicyDecision* d) {
  ++stats_.epistemic_handovers;
  switch (epistemic_gate_.fallback) {
    case core::config::EpistemicFallback::kOrca:
      d->correction = orca_.Decide(input, rng).correction;
      d->action_index = -1;  // ORCA's command is not one of the action set's
      return;
    case core::config::EpistemicFallback::kLookahead: {
      const cf::LookaheadPlan plan =
          cf::PlanLookahead(input.scenario, input.snapshot, input.robot_id,
                            input.layout.robots[static_cast<std::size_t>(input.robot_id)].goal_m,
                            input.consensus_velocity_mps, input.consensus, forecast);
      d->correction = cc::CorrectionFor(input.consensus, plan.command);
      d->action_index = -1;  // the planner's command is not one of the action set's
      return;
    }
    case core::config::EpistemicFallback::kConservative:
      // The shield's most conservative action, with the shield's horizon and margin even where
      // the shield itself is off (its defaults then).
      d->action_index =
          cf::ConservativeAction(safety_shield_, input.snapshot, input.robot_id,
                                 input.scenario.unicycle, input.consensus, actions_, &forecast);
      d->correction = actions_.Correction(d->action_index);
      return;
  }
}

void LearnedPolicy::EndEpisode(const PolicyInput& final_input) {
  if (!frozen_) Complete(final_input);
  pending_.reset();
  FlushNStep();
}

void LearnedPolicy::FlushNStep() {
  ready_.clear();
  n_step_.Flush(&ready_);
  Absorb(ready_);
}

void LearnedPolicy::Absorb(const std::vector<learning::Transition>& n_step_transitions) {
  if (!local_updates_ || !actor_.HasModel()) return;
  for (const learning::Transition& t : n_step_transitions) actor_.UpdatePosterior(t);
}

std::vector<learning::Transition> LearnedPolicy::TakeExperience() {
  return std::exchange(outbox_, {});
}

std::vector<learning::Transition> LearnedPolicy::TakeCounterfactuals() {
  return std::exchange(counterfactuals_, {});
}

void LearnedPolicy::RecordCounterfactual(int vetoed_action) {
  learning::Transition t;
  t.obs = obs_;
  t.action = vetoed_action;
  t.reward = collision_reward_;
  t.next_obs = obs_;  // terminal: never bootstrapped from, kept at the observation size
  t.terminal = true;
  counterfactuals_.push_back(std::move(t));
  ++stats_.counterfactuals;
}

}  // namespace swarm::robot_agent
