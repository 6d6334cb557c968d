#include "core/config/learning_config.hpp"

#include "core/config/field_check.hpp"
#include "core/config/learning_schema.hpp"

namespace swarm::core::config {

std::optional<LearningMode> LearningModeFromName(std::string_view name) {
  if (name == "sync") return LearningMode::kSync;
  if (name == "async") return LearningMode::kAsync;
  return std::nullopt;
}

std::string_view LearningModeName(LearningMode mode) {
  return mode == LearningMode::kAsync ? "async" : "sync";
}

std::optional<ModelSharing> ModelSharingFromName(std::string_view name) {
  if (name == "shared") return ModelSharing::kShared;
  if (name == "per_robot") return ModelSharing::kPerRobot;
  return std::nullopt;
}

std::string_view ModelSharingName(ModelSharing sharing) {
  return sharing == ModelSharing::kPerRobot ? "per_robot" : "shared";
}

std::optional<EpistemicFallback> EpistemicFallbackFromName(std::string_view name) {
  if (name == "orca") return EpistemicFallback::kOrca;
  if (name == "conservative") return EpistemicFallback::kConservative;
  if (name == "lookahead") return EpistemicFallback::kLookahead;
  return std::nullopt;
}

std::string_view EpistemicFallbackName(EpistemicFallback fallback) {
  switch (fallback) {
    case EpistemicFallback::kConservative:
      return "conservative";
    case EpistemicFallback::kLookahead:
      return "lookahead";
    case EpistemicFallback::kOrca:
      break;
  }
  return "orca";
}

ConfigIssues Validate(const LearningConfig& c) {
  ConfigIssues issues = CheckFields(c, "learning.");
  if (!(c.v_min < c.v_max)) issues.push_back({"learning.v_max", "must be > v_min"});
  if (c.lr_end > c.lr_start) issues.push_back({"learning.lr_end", "must be <= lr_start"});
  if (c.epsilon_end > c.epsilon_start) {
    issues.push_back({"learning.epsilon_end", "must be <= epsilon_start"});
  }
  if (c.veto_counterfactuals && !c.safety_shield.enabled) {
    issues.push_back({"learning.veto_counterfactuals", "needs learning.safety_shield.enabled"});
  }
  if (c.shield_anneal.enabled && !c.safety_shield.enabled) {
    issues.push_back({"learning.shield_anneal", "needs learning.safety_shield.enabled"});
  }
  if (c.shield_anneal.enabled && c.shield_anneal.to_episode <= c.shield_anneal.from_episode) {
    issues.push_back({"learning.shield_anneal.to_episode", "must be > from_episode"});
  }
  if (c.veto_counterfactual_within_s != LearningConfig{}.veto_counterfactual_within_s &&
      !c.veto_counterfactuals) {
    issues.push_back({"learning.veto_counterfactual_within_s", "needs learning.veto_counterfactuals"});
  }
  return issues;
}

}  // namespace swarm::core::config
