#pragma once
/// `swarm run|eval --watch [--port P]`: the run's live view at http://127.0.0.1:P/ while it runs.
///   GET /            the replay page (orchestrator/replay_page.hpp) in live mode: it polls
///                    /live.json ten times a second and draws the newest tick
///   GET /live.json   the status document of orchestrator/live_view_status.hpp
/// The frame comes from the LiveFeed the run offers its snapshots to (live_view_feed.hpp); the
/// finished episodes (rates, training curve, policy version) from the run folder's
/// episodes.csv, which both transports append to episode by episode and which the view re-reads
/// when it has grown, at most once per kEpisodesRereadPeriod (so a long run's file is not parsed
/// ten times a second). The run's own threads do nothing for the view but LiveFeed::Offer.
///
/// Construct it before the orchestrator isolates its network (network_isolation.hpp): the port
/// is then bound in the host's namespace, on 127.0.0.1 only (loopback_http_server.hpp).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/metrics.hpp"
#include "orchestrator/live_view_feed.hpp"
#include "orchestrator/loopback_http_server.hpp"

namespace swarm::orchestrator {

/// How often, at most, the view re-reads episodes.csv: the rates and the curve lag the run by
/// up to this much.
inline constexpr std::chrono::milliseconds kEpisodesRereadPeriod{1000};

class LiveView {
 public:
  /// Serves the run of `config` (transport "inproc" or "dds") whose folder is `run_dir`, on
  /// 127.0.0.1:`port` (0: a free port). Throws std::runtime_error if the port cannot be bound.
  LiveView(const core::config::RunConfig& config, const std::filesystem::path& run_dir,
           const std::string& transport, int port);

  LiveFeed& Feed() { return feed_; }
  /// "http://127.0.0.1:<port>/".
  std::string Url() const;
  /// The run's episode loop has ended: the page says so and stops polling.
  void MarkEnded() { running_ = false; }

 private:
  HttpResponse Handle(const std::string& target);
  // episodes.csv again when its size changed since the last read and kEpisodesRereadPeriod has
  // passed (server thread only).
  void RefreshEpisodes();

  LiveFeed feed_;
  std::atomic<bool> running_{true};
  const std::string page_;
  const std::filesystem::path episodes_csv_;
  // Server thread only:
  std::uintmax_t episodes_bytes_{0};
  std::chrono::steady_clock::time_point episodes_read_at_{};
  std::vector<core::formation::EpisodeResult> finished_;
  // Last: it starts serving (calling Handle) as soon as it is constructed.
  LoopbackHttpServer server_;
};

}  // namespace swarm::orchestrator
