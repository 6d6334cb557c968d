#pragma once
/// Weight averaging of one training run's policy checkpoints (stochastic weight averaging,
/// core/math/param_average.hpp; docs/results/formation.md, "Stage 4"): the checkpoints a run
/// wrote along its last episodes (copies of its policy.ckpt) are averaged weight by weight, model
/// by model, and the average is published by the run's learner as it stands in the run's training
/// checkpoint: each posterior refit on the averaged network's features over the replay buffer's
/// newest learning.refit_samples transitions, exactly as every publication refits, one version
/// after the run's last. The result is a policy checkpoint like any other (same header, so `swarm
/// eval` checks and adopts it as usual); the run itself is not changed.
///
/// Averaging is only meaningful along one run at a low learning rate, where the networks stay in
/// one basin: every part must have the training checkpoint's header except the episode count
/// (same policy, observation, action set, model count, seed, scenario, gate, shield and training
/// settings).

#include <filesystem>
#include <vector>

#include "core/config/run_config.hpp"
#include "learner/checkpoint.hpp"

namespace swarm::learner {

/// `config` is the run's config (its config.yaml), `run` its training checkpoint, `parts` the
/// policy checkpoints to average, read from `part_files` (named in errors). Throws
/// CheckpointError if there are no parts, if the training checkpoint does not fit the config, or
/// naming the first part that is not of this run or whose networks differ in shape.
PolicyCheckpoint AverageCheckpoints(const core::config::RunConfig& config,
                                    const TrainingCheckpoint& run,
                                    const std::vector<PolicyCheckpoint>& parts,
                                    const std::vector<std::filesystem::path>& part_files);

}  // namespace swarm::learner
