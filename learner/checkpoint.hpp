#pragma once
/// Learner checkpoints on disk: versioned, checksummed, written atomically.
///
/// Two kinds share one container:
///   - a policy checkpoint: the frozen models (QPolicySnapshot per model), all `swarm eval` and
///     the shipped models/*.ckpt need (kilobytes to a few MB);
///   - a training checkpoint: everything to continue the run exactly (per model the online and
///     target networks, Adam state, replay buffer, last published snapshot; the learner's
///     progress and random engines; per robot the rank-one updates its agent made since the
///     last publication). The agents' other state at an episode start is made afresh each
///     episode (their random streams are seeded per episode and robot, their n-step windows
///     flushed at every episode end), so nothing else changes their future.
///
/// File layout (little-endian):
///   magic "BNLSWCKP" (8 bytes) | format u32 | kind u32 | payload bytes u64 | CRC-32 of the
///   payload u32 | payload.
/// The payload is the header (checkpoint_header.hpp: what the models were trained for, so a
/// checkpoint that does not fit a run is refused with a message naming the field), then the body
/// (VisitBody in checkpoint.cpp): the models, and for a training checkpoint the progress. Both are
/// encoded by their field declarations (core/math/state_fields.hpp; checkpoint_codec.hpp gives
/// the encoding), so the writer, the reader and the compatibility fingerprint share one list of
/// fields. Writing is atomic (idl/files/file_write.hpp): a crash or a failed write leaves the old
/// checkpoint, never half of one.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/learning/q_learner.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "idl/files/file_write.hpp"
#include "learner/checkpoint_error.hpp"
#include "learner/checkpoint_fingerprint.hpp"
#include "learner/checkpoint_header.hpp"
#include "learner/learner.hpp"

namespace swarm::learner {

/// The format this build writes; it reads formats 1 to 6. Format 5 adds, after the progress, the
/// agents' rank-one updates since the last publication (ActorUpdates, one list per robot), so a
/// resumed run plays exactly the episodes of the uninterrupted one; a format-4 training
/// checkpoint resumes with empty lists. Format 4 writes the header from its
/// declaration and adds the training settings (TrainingSettings) that a resume must keep. Formats
/// 1-3 wrote the header by hand (checkpoint_legacy.hpp: format 2 added the threat gate, format 3
/// the safety shield); their bodies are stored as format 4 stores them, so their models load
/// bit for bit (the shipped models/bnl_ids_formation.ckpt is format 3). A format-1-3 training
/// checkpoint reads, but cannot be resumed (CheckResumable).
/// Format 6 adds, after the header's declared fields, the header extensions
/// (VisitHeaderExtensions: the calibrated epistemic gate); formats 1-5 read with no gate, which
/// `swarm eval` reports.
inline constexpr std::uint32_t kCheckpointFormat = 6;

enum class CheckpointKind : std::uint32_t { kPolicy = 1, kTraining = 2 };

/// Before evaluating `header`'s models in a run of `config`: the threat gate and the safety
/// shield they were trained with are part of the policy. For each of the two, a config without
/// it takes the checkpoint's; a config that turns it on keeps its own if the checkpoint has none
/// (evaluating a policy trained without it with it, as the config asks) and must equal the
/// checkpoint's otherwise (CheckpointError naming both). The epistemic gate is adopted the same
/// way from the header's calibrated one (none: the config's stays).
void AdoptTrainedFilters(const CheckpointHeader& header, core::config::RunConfig* config,
                         const std::filesystem::path& file);

/// "the safety shield at horizon H s, margin M m": how messages name a shield.
std::string DescribeShield(const core::config::SafetyShieldConfig& shield);

struct PolicyCheckpoint {
  CheckpointHeader header;
  std::vector<core::learning::QPolicySnapshot> models;
};

struct TrainingCheckpoint {
  CheckpointHeader header;
  std::vector<core::learning::QLearnerState> models;
  LearnerProgress progress;
  std::vector<ActorUpdates> actors;  ///< per robot; empty when read from format 4 and older
};

/// What an evaluation takes from the checkpoint it evaluates, once config->run.policy is the
/// checkpoint's policy: checks that the models fit (CheckCompatible), adopts the trained filters
/// (AdoptTrainedFilters) and the network's hidden sizes and C51 support (AdoptTrainedNetwork).
/// Shared by `swarm eval` (orchestrator/run_job.cpp) and the Python package's FormationEnv.
/// Throws CheckpointError naming `file`.
void AdoptTrainedNetwork(const PolicyCheckpoint& ckpt, core::config::RunConfig* config);
void AdoptEvalCheckpoint(const PolicyCheckpoint& ckpt, const std::filesystem::path& file,
                         core::config::RunConfig* config);
/// Atomic writes in format kCheckpointFormat. Throw runfiles::WriteError naming the file and the reason
/// (strerror); the checkpoint that was at `path` is then left as it was.
void WritePolicyCheckpoint(const std::filesystem::path& path, const PolicyCheckpoint& checkpoint);
void WriteTrainingCheckpoint(const std::filesystem::path& path,
                             const TrainingCheckpoint& checkpoint);

/// Reads a policy checkpoint; a training checkpoint is accepted too (its last published models).
/// Throws CheckpointError naming the file and what is wrong: missing, unreadable, truncated,
/// corrupt (checksum; the field being read when the bytes ran out), foreign (magic), of a newer
/// format, or whose models are inconsistent.
PolicyCheckpoint ReadPolicyCheckpoint(const std::filesystem::path& path);
/// Reads a training checkpoint (CheckpointError as above, and for a policy checkpoint).
TrainingCheckpoint ReadTrainingCheckpoint(const std::filesystem::path& path);

/// Where a run folder keeps them: checkpoints/learner.ckpt (training) and checkpoints/policy.ckpt.
std::filesystem::path TrainingCheckpointPath(const std::filesystem::path& run_dir);
std::filesystem::path PolicyCheckpointPath(const std::filesystem::path& run_dir);

/// Both checkpoints of a learner after `episodes` episodes of a run of `config` (runfiles::WriteError
/// as above; the training checkpoint is written first).
void WriteRunCheckpoints(const std::filesystem::path& run_dir,
                         const core::config::RunConfig& config, const Learner& learner);

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320) of `size` bytes.
std::uint32_t Crc32(const unsigned char* data, std::size_t size);

}  // namespace swarm::learner
