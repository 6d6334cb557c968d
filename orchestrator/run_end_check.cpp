#include "orchestrator/run_end_check.hpp"

#include <algorithm>
#include <exception>

#include "learner/checkpoint.hpp"

namespace swarm::orchestrator {

namespace fs = std::filesystem;

namespace {

// World exit status after STOP (world_sim/world_node.hpp).
constexpr int kWorldStopped = 4;
constexpr int kDiscoveryTimeout = 3;

bool OutlivedGrace(const RunEndContext& c, int index) {
  return std::find(c.outlived_grace.begin(), c.outlived_grace.end(), index) !=
         c.outlived_grace.end();
}

// "world ended with exit status 5: swarm-world: cannot write ...; see RUN/logs/world.log".
std::string Describe(const Supervisor& s, const RunEndContext& c, int index) {
  std::string how;
  if (OutlivedGrace(c, index)) {
    how = "did not end within " + std::to_string(c.grace.count() / 1000) +
          " s of STOP and was killed";
  } else {
    how = s.GiveUpReason(index);
    if (how.empty()) {
      const int status = s.ExitStatus(index);
      how = "ended with " + (status < 0 ? "signal " + std::to_string(-status)
                                        : "exit status " + std::to_string(status));
      if (!s.LastWords(index).empty()) how += ": " + s.LastWords(index);
    }
  }
  return s.Name(index) + " " + how + "; see " + s.LogFile(index).string();
}

bool EndedWell(const Supervisor& s, const RunEndContext& c, int index, bool stop_is_ok) {
  if (OutlivedGrace(c, index)) return false;
  const int status = s.ExitStatus(index);
  return status == 0 || (stop_is_ok && status == kWorldStopped);
}

// The learner ended with 0: its report must be this run's and its checkpoints on disk.
void CheckLearnerResults(const RunEndContext& c, RunEndCheck* check) {
  const fs::path stats = c.out_dir / "logs" / "learner_stats.json";
  try {
    check->learner = learner::ReadLearnerReport(stats, c.run_id);
  } catch (const std::exception& e) {
    check->failures.push_back("learner ended without its final report: " + std::string(e.what()));
    return;
  }
  for (const fs::path& ckpt :
       {learner::TrainingCheckpointPath(c.out_dir), learner::PolicyCheckpointPath(c.out_dir)}) {
    if (!fs::is_regular_file(ckpt)) {
      check->failures.push_back("learner ended without its checkpoint " + ckpt.string());
    }
  }
}

}  // namespace

RunEndCheck CheckRunEnd(const Supervisor& s, const RunEndContext& c) {
  RunEndCheck check;
  for (int i = 0; i < s.NumChildren(); ++i) {
    if (i == c.world_index) {
      if (EndedWell(s, c, i, c.interrupted)) continue;
      check.failures.push_back(Describe(s, c, i));
      if (!c.interrupted && s.ExitStatus(i) == kDiscoveryTimeout) check.exit_code = 3;
    } else if (i == c.learner_index) {
      if (!EndedWell(s, c, i, false)) {
        check.failures.push_back(Describe(s, c, i));
      } else if (c.learner_trains) {
        CheckLearnerResults(c, &check);
      }
    } else if (!EndedWell(s, c, i, false)) {
      check.notes.push_back(Describe(s, c, i));
    }
  }
  if (!check.failures.empty() && check.exit_code == 0) check.exit_code = 1;
  return check;
}

}  // namespace swarm::orchestrator
