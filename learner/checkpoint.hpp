#pragma once
/// Learner checkpoints on disk: versioned, checksummed, written atomically.
///
/// Two kinds share one container:
///   - a policy checkpoint: the frozen models (QPolicySnapshot per model), all `swarm eval` and
///     the shipped models/*.ckpt need (kilobytes to a few MB);
///   - a training checkpoint: everything to continue training exactly (per model the online and
///     target networks, Adam state, replay buffer, last published snapshot; the learner's
///     progress and random engines).
///
/// File layout (little-endian):
///   magic "BNLSWCKP" (8 bytes) | format u32 | kind u32 | payload bytes u64 | CRC-32 of the
///   payload u32 | payload.
/// The payload starts with the header below (what the model was trained for), so a checkpoint
/// that does not fit a run is refused with a message naming the difference. Writing goes to a
/// temporary file in the same folder, fsync, rename, fsync of the folder: a crash leaves either
/// the old or the new checkpoint, never half of one.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/learning/q_learner.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "learner/learner.hpp"

namespace swarm::learner {

/// The newest format this build reads and writes. Format 2 adds the threat gate to the header,
/// format 3 the safety shield (and a flag saying whether the gate follows). A checkpoint is
/// written in the oldest format that holds its header: trained with neither, format 1 (the same
/// bytes as before either existed); with the gate only, format 2; with the shield, format 3. A
/// format-1 file reads as trained without both, a format-2 file as trained without the shield.
inline constexpr std::uint32_t kCheckpointFormat = 3;

enum class CheckpointKind : std::uint32_t { kPolicy = 1, kTraining = 2 };

/// A checkpoint that cannot be used: unreadable, corrupt, foreign, of another format version,
/// or not fitting the run. what() is one line for the user.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the models were trained for.
struct CheckpointHeader {
  std::string policy;    ///< "bnl-ids" | "bnl-ts" | "dqn"
  std::string sharing;   ///< "shared" | "per_robot"
  int models{1};
  int observation_bodies{7};
  double sensing_range_m{10.0};
  double observation_horizon_s{3.0};
  int obs_dim{0};
  std::vector<double> speed_deltas_mps;
  std::vector<double> heading_deltas_rad;
  std::int64_t episodes{0};  ///< episodes trained when it was written
  std::uint64_t seed{0};     ///< the training run's master seed
  std::string scenario;      ///< the training run's scenario name
  core::config::ThreatGateConfig threat_gate;  ///< the gate it was trained with (formats 2, 3)
  core::config::SafetyShieldConfig safety_shield;  ///< the shield it was trained with (format 3)
  bool operator==(const CheckpointHeader&) const = default;
};

/// The header a run of `config` would write after `episodes` episodes.
CheckpointHeader MakeHeader(const core::config::RunConfig& config, std::int64_t episodes);

/// Throws CheckpointError naming the first difference that makes `header`'s models unusable in
/// a run of `config` (policy kind, observation, action set, model count).
void CheckCompatible(const CheckpointHeader& header, const core::config::RunConfig& config,
                     const std::filesystem::path& file);

/// Before evaluating `header`'s models in a run of `config`: the threat gate and the safety
/// shield they were trained with are part of the policy. For each of the two, a config without
/// it takes the checkpoint's; a config that turns it on keeps its own if the checkpoint has none
/// (evaluating a policy trained without it with it, as the config asks) and must equal the
/// checkpoint's otherwise (CheckpointError naming both).
void AdoptTrainedFilters(const CheckpointHeader& header, core::config::RunConfig* config,
                         const std::filesystem::path& file);

struct PolicyCheckpoint {
  CheckpointHeader header;
  std::vector<core::learning::QPolicySnapshot> models;
};

struct TrainingCheckpoint {
  CheckpointHeader header;
  std::vector<core::learning::QLearnerState> models;
  LearnerProgress progress;
};

/// Atomic writes (file comment). Throw std::runtime_error on I/O failure.
void WritePolicyCheckpoint(const std::filesystem::path& path, const PolicyCheckpoint& checkpoint);
void WriteTrainingCheckpoint(const std::filesystem::path& path,
                             const TrainingCheckpoint& checkpoint);

/// Reads a policy checkpoint; a training checkpoint is accepted too (its last published models).
/// Throws CheckpointError for a missing, truncated, corrupt (checksum), foreign (magic) or
/// newer-format file, or one whose models are inconsistent.
PolicyCheckpoint ReadPolicyCheckpoint(const std::filesystem::path& path);
/// Reads a training checkpoint (CheckpointError as above, and for a policy checkpoint).
TrainingCheckpoint ReadTrainingCheckpoint(const std::filesystem::path& path);

/// Where a run folder keeps them: checkpoints/learner.ckpt (training) and checkpoints/policy.ckpt.
std::filesystem::path TrainingCheckpointPath(const std::filesystem::path& run_dir);
std::filesystem::path PolicyCheckpointPath(const std::filesystem::path& run_dir);

/// Both checkpoints of a learner after `episodes` episodes of a run of `config`.
void WriteRunCheckpoints(const std::filesystem::path& run_dir,
                         const core::config::RunConfig& config, const Learner& learner);

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320) of `size` bytes.
std::uint32_t Crc32(const unsigned char* data, std::size_t size);

}  // namespace swarm::learner
