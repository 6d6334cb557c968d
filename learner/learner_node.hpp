#pragma once
/// The central learner over DDS (exe swarm-learner): reads every robot's swarm/experience, runs
/// the Learner (learner.hpp) and publishes each new model version on swarm/policy
/// (transient-local, keep-last 1 per model, so a late or restarted agent gets the newest at once).
///
/// Endpoints: readers swarm/experience and swarm/run_control (and swarm/world_state while a
/// resumed learner joins), writer swarm/policy.
///
/// Checkpoints (checkpoint.hpp) go to <run>/checkpoints/: learner.ckpt (training state) and
/// policy.ckpt (the models alone, what `swarm eval` takes) every
/// learning.checkpoint_every_episodes episodes and at the end (STOP, also when the run was
/// interrupted: the checkpoint of the episodes processed). With --resume the learner starts from
/// learner.ckpt when it exists (a restart after a crash, or `swarm run --resume`), afresh
/// otherwise (a restart before the first checkpoint): episodes played since that checkpoint are
/// lost to learning. In sync mode it then reads swarm/world_state (the world's writer only) until
/// it has joined the run at the world's episode (Learner::JoinAt; at the oldest experience heard
/// if that comes first); an episode joined in progress that stays incomplete 2 s after the world
/// finished it (or at STOP) is processed with what arrived. In
/// sync mode an episode whose experience stays incomplete for learning.sync_timeout_s while
/// later ones arrive (a dead agent) is processed with what arrived.
///
/// Serving (--serve FILE, `swarm eval`): publishes the models of a policy checkpoint and waits
/// for STOP; nothing is learned.
///
/// It ends on STOP (after a short drain of the last experience), writing the final checkpoints
/// and then logs/learner_stats.json (stamped with the run id: learner_report.hpp). A checkpoint or
/// the stats file that cannot be written ends it with runfiles::WriteError (main: exit
/// cli::kExitCannotWrite, the file and the reason in its failure note), so `swarm run` never
/// ends well without the final checkpoints.

#include <cstdint>
#include <filesystem>

#include "core/config/run_config.hpp"

namespace swarm::learner {

struct LearnerNodeOptions {
  int domain_id{0};
  std::uint64_t run_id{0};
  std::filesystem::path out_dir;  ///< run folder (exists)
  /// The run's identity folder (idl/provenance.hpp): whose run_control to obey.
  std::filesystem::path identities;
  bool resume{false};
  std::filesystem::path serve;  ///< non-empty: serve this policy checkpoint
};

/// Runs until STOP. Returns 0, or 2 for a checkpoint that does not fit the run. Throws
/// runfiles::WriteError when it cannot write a checkpoint or its report, std::runtime_error on DDS
/// errors.
int RunLearnerNode(const core::config::RunConfig& config, const LearnerNodeOptions& options);

}  // namespace swarm::learner
