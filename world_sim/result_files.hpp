#pragma once
/// The run folder's result files as streams: trajectories.csv, episodes.csv and
/// logs/episode_times.csv grow episode by episode and are flushed after each one, so a run that
/// dies keeps every episode it finished and memory does not grow with the number of episodes.
///
/// Commit rule: an episode is complete when its row is in episodes.csv (written after its
/// trajectory rows). A restarted world (or a resumed run) cuts the rows of later episodes out of
/// the other files with TruncateResults and continues at NextEpisodeOnDisk.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace swarm::world_sim {

/// One CSV file written row block by row block. A new file (or, without append, any file) starts
/// with `header`; with append an existing non-empty file is extended as it is.
class CsvAppender {
 public:
  /// Throws std::runtime_error if the file cannot be opened.
  CsvAppender(const std::filesystem::path& path, std::string_view header, bool append);
  /// Writes `rows` (each ending in '\n') and flushes. Throws std::runtime_error on failure.
  void Append(std::string_view rows);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

/// 1 + the last episode number in episodes.csv, but at least `first_episode`; `first_episode` if
/// the file is missing or has no rows. Throws std::runtime_error for a malformed file.
int NextEpisodeOnDisk(const std::filesystem::path& run_dir, int first_episode);

/// Drops the rows of episodes >= first_episode from episodes.csv, trajectories.csv,
/// decisions.csv and logs/episode_times.csv of `run_dir` (missing files are skipped). Throws std::runtime_error on
/// I/O failure.
void TruncateResults(const std::filesystem::path& run_dir, int first_episode);

}  // namespace swarm::world_sim
