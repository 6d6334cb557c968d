#pragma once
/// The end of a DDS run, checked process by process after STOP and its grace period: a run ends
/// well only if every process that holds its results ended well. Rules:
///   - world: exit 0, or 4 (stopped by STOP) when the run was interrupted; exit 3 (discovery
///     timeout) makes the run's exit 3; anything else fails the run.
///   - learner (a learned policy): exit 0, and when it trained, a logs/learner_stats.json
///     written by this run (learner_report.hpp: an earlier run's file is refused as stale) and
///     both checkpoints on disk (it writes the report after them). A learner that failed to
///     write its final checkpoint, or ran past the grace period and was killed, fails the run:
///     a learning run never ends well without its checkpoints.
///   - agents: a non-zero end is noted, not fatal (the world held the robot; the run stands).
/// Each failure is one line naming the process, how it ended, the reason it left
/// (Supervisor::LastWords, e.g. "cannot write RUN/checkpoints/learner.ckpt: No space left on
/// device") and its log file.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "learner/learner_report.hpp"
#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

struct RunEndContext {
  int world_index{0};
  int learner_index{-1};       ///< -1: no learner
  bool learner_trains{false};  ///< false: it only served a checkpoint (swarm eval)
  bool interrupted{false};
  /// Children still running when the grace period after STOP ran out (then killed).
  std::vector<int> outlived_grace;
  std::chrono::milliseconds grace{0};
  std::filesystem::path out_dir;
  std::uint64_t run_id{0};
};

struct RunEndCheck {
  int exit_code{0};                               ///< 0 ok, 1 a process failed, 3 discovery timeout
  std::vector<std::string> failures;              ///< why the run failed, one line per process
  std::vector<std::string> notes;                 ///< agents that ended badly (the run stands)
  std::optional<learner::LearnerReport> learner;  ///< the learner's report, when it trained
};

/// Applies the rules above to the ended children of `supervisor`.
RunEndCheck CheckRunEnd(const Supervisor& supervisor, const RunEndContext& context);

}  // namespace swarm::orchestrator
