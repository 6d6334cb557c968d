#pragma once
/// `swarm run --transport dds`: claims a domain id, generates the Cyclone config, launches and
/// supervises the world, agent and (for a learned policy) learner processes, publishes
/// run_control, shows progress and collects the world's and the learner's figures into a
/// RunReport.
///
/// The orchestrator is itself a participant with a run_control writer (transient-local, so a
/// restarted agent still sees it) and best-effort world_state readers (they never slow the
/// world down): one of the world's progress view (partition wire::kWorldProgressPartition: the
/// header and the held robots) for the progress line and the hung-agent watch, and with
/// --watch one of the whole snapshot for the live view.

#include <filesystem>
#include <string>

#include "core/config/run_config.hpp"
#include "orchestrator/cli.hpp"
#include "orchestrator/live_view.hpp"
#include "orchestrator/report.hpp"
#include "orchestrator/run_job.hpp"
#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

struct DdsRunOutcome {
  /// 0 ok; 1 a process failed (run_end_check.hpp), or is down for good during the run
  /// (Supervisor::Unrecoverable()); 3 discovery timeout; 130 interrupted
  int exit_code{0};
  RunReport report;  ///< valid when exit_code is 0 or 130 (then marked interrupted)
  std::string failure;  ///< exit codes 1 and 3: the first failure, in words (printed already)
};

/// Runs the job (its config already written to out_dir/config.yaml) over DDS. `live` (may be
/// null: no --watch) is offered every whole world_state sample the monitor's live-view reader
/// takes. While it
/// runs, out_dir/observe.json says how to observe it (orchestrator/observer_file.hpp).
DdsRunOutcome RunOverDds(const RunJob& job, const std::filesystem::path& bin_dir,
                         const SignalWatch& signals, LiveView* live);

}  // namespace swarm::orchestrator
