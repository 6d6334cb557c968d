#pragma once
/// The run folder's result files as streams: trajectories.csv, episodes.csv and
/// logs/episode_times.csv grow episode by episode and are flushed after each one, so a run that
/// dies keeps every episode it finished and memory does not grow with the number of episodes.
///
/// Commit rule: an episode is complete when its row is in episodes.csv (written after its
/// trajectory rows). A restarted world (or a resumed run) cuts the rows of later episodes out of
/// the other files with TruncateResults and continues at NextEpisodeOnDisk.
///
/// Whole rows: no file is ever left ending in part of a row. A block of rows goes to the file in
/// write(2) calls straight from memory (no stream buffer: once Append returns, a crash of the
/// process loses nothing of it); if a write fails (disk full, quota, EIO), the file is cut back
/// to its size before the block and Append throws runfiles::WriteError naming the file and the
/// reason (idl/files/file_write.hpp). A row that a kill -9 or a power loss cut in half is cut off
/// when the file is opened again to append, and by TruncateResults.

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace swarm::world_sim {

/// One CSV file written block of rows by block of rows. A new file (or, without append, any
/// file) starts with `header`; with append an existing file is extended after its last whole
/// row (a partial last row is cut off; a file without even a whole header starts anew).
class CsvAppender {
 public:
  /// Throws runfiles::WriteError if the file cannot be opened, cut or given its header.
  CsvAppender(const std::filesystem::path& path, std::string_view header, bool append);
  ~CsvAppender();
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;

  /// Writes `rows` (each ending in '\n') whole, or not at all: on failure the file is cut back
  /// to Size() and runfiles::WriteError is thrown.
  void Append(std::string_view rows);
  /// Bytes in the file, all of them whole rows.
  std::uint64_t Size() const { return size_; }
  /// Cuts the file back to `size` bytes (<= Size(), a row boundary: an earlier Size()), e.g. to
  /// undo the rows of an episode whose commit failed. Throws runfiles::WriteError.
  void CutTo(std::uint64_t size);

 private:
  std::filesystem::path path_;
  int fd_{-1};
  std::uint64_t size_{0};
};

/// 1 + the last episode number in episodes.csv, but at least `first_episode`; `first_episode` if
/// the file is missing or has no rows. A partial last row does not count. Throws
/// std::runtime_error for a malformed file.
int NextEpisodeOnDisk(const std::filesystem::path& run_dir, int first_episode);

/// Cuts episodes.csv, trajectories.csv, decisions.csv and logs/episode_times.csv of `run_dir`
/// (missing files are skipped) before their first row of an episode >= first_episode, or before
/// a partial last row. The rows are in episode order (as RunRecorder writes them), so what goes
/// is a tail: the file is truncated in place, which needs no free space (a full disk does not
/// stop a restart). Throws runfiles::WriteError if a file cannot be cut, std::runtime_error for
/// a malformed row.
void TruncateResults(const std::filesystem::path& run_dir, int first_episode);

}  // namespace swarm::world_sim
