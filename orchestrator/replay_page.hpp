#pragma once
/// The replay page of a run folder: replay.html, one self-contained static file that animates the
/// run's episodes on a canvas (robots with headings, obstacles, formation edges, goals, arena
/// walls and boxes, collisions and near misses, the episode outcome), with play/pause, speed, a
/// scrubber and an episode picker, and for a learned policy each robot's chosen action and its
/// epistemic uncertainty zeta over time (decisions.csv). The data is embedded as JSON in the page;
/// the page loads nothing (its Content-Security-Policy forbids any fetch) and runs no external
/// script. The page template is orchestrator/replay_page.html, embedded at build time.
///
/// Inputs, all from the run folder: config.yaml (the resolved scenario: arena, boxes, robots,
/// goals, graph, action set), episodes.csv (which episodes are finished, and how each ended),
/// trajectories.csv (every body at every tick) and, if present, decisions.csv. Only finished
/// episodes (rows of episodes.csv) are shown, the first `max_episodes` of them; the page says
/// "showing N of M episodes" when that is fewer than all. Positions are embedded as the very text
/// trajectories.csv holds (the shortest round-trip form), so the page draws exactly those
/// doubles.
///
/// The live view of a running run (orchestrator/live_view.hpp) serves the same page in live mode
/// (LiveReplayPage): no embedded episodes; it polls its own origin's /live.json and draws the
/// newest tick, the rates so far, the training curve and the policy version.
///
/// URL parameters: replay.html?episode=E&tick=T opens at that frame (a frame not on the page is
/// named in the status line; the page then opens at its first frame).
///
/// Page API (for tests and scripting, documented in the template): window.replay.seek(episode,
/// tick) draws that frame; window.replay.drawnPositions() returns what the last draw put on the
/// canvas, one {id, kind, x, y, heading, px, py} per body (world metres and canvas pixels);
/// window.replay.drawnFrame() the {episode, tick} of that draw.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/config/run_config.hpp"

namespace swarm::orchestrator {

/// Episodes a run embeds in its page by default (`swarm replay --episodes N` rewrites it with
/// another count). About 0.25 MB of page per 500-tick episode of 8 bodies.
inline constexpr int kDefaultReplayEpisodes = 10;

/// A run folder the page cannot be made from: a file missing or malformed. what() is one line
/// naming the file and the problem.
class ReplayInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayPageSummary {
  int shown{0};                ///< episodes embedded
  int total{0};                ///< finished episodes in episodes.csv
  std::filesystem::path path;  ///< the page written
};

/// Writes run_dir/replay.html with the first `max_episodes` (>= 1) finished episodes. The page
/// is written atomically (idl/files/file_write.hpp), so a failure leaves no half-written page.
/// Throws ReplayInputError for a missing or malformed input (or max_episodes < 1),
/// runfiles::WriteError naming the file and the reason if the page cannot be written.
ReplayPageSummary WriteReplayPage(const std::filesystem::path& run_dir, int max_episodes);

/// The page in live mode for a run of `config` over `transport` ("inproc", "dds"): the scenario
/// embedded, the episodes streamed from /live.json (orchestrator/live_view_status.hpp).
std::string LiveReplayPage(const core::config::RunConfig& config, const std::string& transport);

}  // namespace swarm::orchestrator
