#include "idl/run_shape.hpp"

#include <spdlog/spdlog.h>

#include "core/formation/action_set.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/learning_setup.hpp"
#include "core/formation/observation.hpp"

namespace swarm::wire {

namespace cf = core::formation;

RunShape MakeRunShape(const core::config::RunConfig& config) {
  RunShape s;
  const cf::ScenarioLayout layout = cf::BuildLayout(config.scenario);
  s.robots = layout.robot_count;
  s.bodies = layout.BodyCount();
  s.episodes = config.run.episodes;
  s.num_actions = cf::ActionSet(config.scenario.actions).Size();
  s.observation_size = cf::ObservationSize(cf::MakeObservationConfig(config.learning));
  if (core::config::IsLearned(config.run.policy)) {
    const core::config::LearningConfig& l = config.learning;
    s.atoms = l.atoms;
    s.feature_size = l.hidden_sizes.empty() ? 0 : l.hidden_sizes.back();
    s.models = cf::NumModels(l, config.scenario);
    s.bayesian = cf::MakeQLearnerConfig(config.run.policy, l).bayesian;
    s.layer_sizes.push_back(s.observation_size);
    s.layer_sizes.insert(s.layer_sizes.end(), l.hidden_sizes.begin(), l.hidden_sizes.end());
    s.layer_sizes.push_back(s.num_actions * s.atoms);
  }
  return s;
}

void SampleDrops::Drop(const Rejection& rejection) {
  if (counts_[rejection.reason]++ == 0) {
    spdlog::warn("{}: dropped a {} sample ({}): {}; further drops of this kind are only counted",
                 who_, topic_, runfiles::DropReasonName(rejection.reason), rejection.detail);
  }
}

void SampleDrops::DropForeign(std::string_view writer_role) {
  Drop({runfiles::DropReason::kForeign, "its writer is not the one named in the run's " +
                                            std::string(writer_role) + " identity file"});
}

}  // namespace swarm::wire
