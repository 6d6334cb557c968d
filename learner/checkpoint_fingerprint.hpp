#pragma once
/// Which checkpoints fit which runs: the compatibility fingerprint of a checkpoint header, the
/// fields a run must share with it (their Match in the declaration, checkpoint_header.hpp) with
/// their values as text, and the two checks built on it.

#include <filesystem>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "learner/checkpoint_header.hpp"

namespace swarm::learner {

/// What a run does with a checkpoint's models.
enum class CheckpointUse {
  kEvaluate,  ///< run them frozen (swarm eval, --serve): Match::kModel fields must be equal
  kResume,    ///< train them on (--resume, swarm average): kModel and kTraining fields
};

/// One field of a fingerprint: its key ("learning.atoms") and its value as text ("51"; numbers
/// in the shortest form that reads back as the same value, lists as "[a, b]").
struct FingerprintField {
  std::string key;
  std::string value;
  bool operator==(const FingerprintField&) const = default;
};

/// Every field of `header` a run must share for `use`, in declaration order. Two headers fit
/// each other for `use` exactly when their fingerprints are equal; a field that is declared
/// with kModel or kTraining is in it, whatever its type.
std::vector<FingerprintField> CompatibilityFingerprint(const CheckpointHeader& header,
                                                       CheckpointUse use);

/// Before evaluating or serving `header`'s models in a run of `config`: throws CheckpointError
/// naming the first field that differs, with the checkpoint's and the run's value ("file: was
/// trained with learning.observation_bodies = 7; the run's config gives 2 ...").
void CheckCompatible(const CheckpointHeader& header, const core::config::RunConfig& config,
                     const std::filesystem::path& file);

/// Before training `header`'s models on in a run of `config` (resume, average): as
/// CheckCompatible, over the training settings too (learning.atoms, v_min, v_max, discount,
/// n_step, prior_*, hidden_sizes, replay_capacity). A checkpoint of formats 1-3 records none of
/// them and is refused with a message saying what to do instead.
void CheckResumable(const CheckpointHeader& header, const core::config::RunConfig& config,
                    const std::filesystem::path& file);

}  // namespace swarm::learner
