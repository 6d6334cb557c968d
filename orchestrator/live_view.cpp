#include "orchestrator/live_view.hpp"

#include <charconv>
#include <stdexcept>
#include <system_error>

#include "orchestrator/live_view_status.hpp"
#include "orchestrator/replay_page.hpp"
#include "world_sim/run_recorder.hpp"

namespace swarm::orchestrator {

namespace fs = std::filesystem;

namespace {

// K of "/live.json?from=K" (0 when absent or not a whole number: the page then gets every row).
std::size_t CurveFrom(const std::string& target) {
  const std::size_t at = target.find("from=");
  if (at == std::string::npos) return 0;
  std::size_t k = 0;
  const char* begin = target.data() + at + 5;
  const std::from_chars_result r = std::from_chars(begin, target.data() + target.size(), k);
  return r.ec == std::errc() ? k : 0;
}

}  // namespace

LiveView::LiveView(const core::config::RunConfig& config, const fs::path& run_dir,
                   const std::string& transport, int port)
    : page_(LiveReplayPage(config, transport)),
      episodes_csv_(run_dir / "episodes.csv"),
      server_(port, [this](const std::string& target) { return Handle(target); }) {}

std::string LiveView::Url() const {
  return "http://127.0.0.1:" + std::to_string(server_.Port()) + "/";
}

void LiveView::RefreshEpisodes() {
  const auto now = std::chrono::steady_clock::now();
  if (now - episodes_read_at_ < kEpisodesRereadPeriod) return;
  std::error_code error;
  const std::uintmax_t bytes = fs::file_size(episodes_csv_, error);
  if (error || bytes == episodes_bytes_) return;  // not written yet, or unchanged
  try {
    finished_ = world_sim::ReadEpisodesCsv(episodes_csv_);
    episodes_bytes_ = bytes;
    episodes_read_at_ = now;
  } catch (const std::runtime_error&) {
    // A row being appended right now reads as malformed: keep the rows read last time and read
    // the file again at the next poll (episodes_bytes_ unchanged).
  }
}

HttpResponse LiveView::Handle(const std::string& target) {
  const std::string path = target.substr(0, target.find('?'));
  if (path == "/" || path == "/index.html") return {200, "text/html; charset=utf-8", page_};
  if (path == "/live.json") {
    RefreshEpisodes();
    return {200, "application/json",
            LiveStatusJson(feed_.Latest(), finished_, CurveFrom(target), running_)};
  }
  return {404, "text/plain; charset=utf-8", "not found: " + path + " (the live view serves / and /live.json)\n"};
}

}  // namespace swarm::orchestrator
