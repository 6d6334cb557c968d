#include "learner/checkpoint_average.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/formation/action_set.hpp"
#include "core/formation/learning_setup.hpp"
#include "core/learning/q_learner.hpp"
#include "core/math/param_average.hpp"
#include "core/math/rng.hpp"

namespace swarm::learner {

namespace fs = std::filesystem;

PolicyCheckpoint AverageCheckpoints(const core::config::RunConfig& config,
                                    const TrainingCheckpoint& run,
                                    const std::vector<PolicyCheckpoint>& parts,
                                    const std::vector<fs::path>& part_files) {
  if (parts.empty()) throw CheckpointError("no checkpoints to average");
  if (parts.size() != part_files.size()) {
    throw std::invalid_argument("AverageCheckpoints: one file name per part");
  }
  CheckResumable(run.header, config, "the run's training checkpoint");
  const std::size_t models = run.models.size();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    CheckpointHeader h = parts[k].header;
    h.episodes = run.header.episodes;
    if (!(h == run.header) || parts[k].models.size() != models) {
      throw CheckpointError(part_files[k].string() +
                            ": not a checkpoint of this run (its policy, observation, action "
                            "set, models, seed, scenario, gate, shield or training settings "
                            "differ from the run's)");
    }
  }
  PolicyCheckpoint out;
  out.header = run.header;
  const int obs_dim = run.header.obs_dim;
  const int actions = core::formation::ActionSet(config.scenario.actions).Size();
  const core::learning::QLearnerConfig learner_config =
      core::formation::MakeQLearnerConfig(config.run.policy, config.learning);
  for (std::size_t m = 0; m < models; ++m) {
    std::vector<core::math::MlpParams> networks;
    for (const PolicyCheckpoint& p : parts) networks.push_back(p.models[m].network);
    core::math::MlpParams mean;
    try {
      mean = core::math::AverageParams(networks);
    } catch (const std::invalid_argument&) {
      throw CheckpointError("model " + std::to_string(m) +
                            ": the checkpoints' networks differ in shape");
    }
    // The initial draw is overwritten by Restore; any engine will do.
    core::math::Rng unused(0);
    try {
      core::learning::QLearner learner(obs_dim, actions, learner_config, unused);
      learner.Restore(run.models[m]);
      out.models.push_back(learner.PublishNetwork(mean));
    } catch (const std::invalid_argument& e) {
      throw CheckpointError("model " + std::to_string(m) + " does not fit the run's learner: " +
                            e.what());
    }
  }
  return out;
}

}  // namespace swarm::learner
