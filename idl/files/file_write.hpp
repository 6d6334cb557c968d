#pragma once
/// Writing the run folder's files so that every failure is loud and nothing half-written stays:
/// one error type that names the file and the system's reason (strerror(errno)), and the two
/// ways a run writes a file: a small file replaced whole (metrics.json, the stats files) and a
/// file that grows by whole rows (world_sim/result_files.hpp).
///
/// A process that catches WriteError cannot save its results; it exits with
/// cli::kExitCannotWrite (cli/command_line.hpp), which the supervisor does not restart more than
/// once (orchestrator/supervisor.hpp): a full disk does not heal by restarting.

#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace swarm::runfiles {

/// A file of the run could not be written. what() is one line: "cannot write FILE: REASON".
class WriteError : public std::runtime_error {
 public:
  /// REASON is strerror(error_number), e.g. "No space left on device".
  WriteError(const std::filesystem::path& file, int error_number);
  /// ... and the step that failed: "cannot write FILE: REASON (STEP)".
  WriteError(const std::filesystem::path& file, int error_number, const std::string& step);
  /// A message that already names the file and the reason (e.g. a checkpoint writer's).
  explicit WriteError(const std::string& message);
};

/// Replaces `path` with the concatenation of `parts` atomically: a temporary file PATH.tmp in
/// the same folder (created if missing), written whole and fsynced, renamed over `path`, then
/// the folder fsynced so the rename is on disk too. A crash or a failure leaves the old file or
/// the new one, never half of one; on failure the temporary file is removed and `path` is as it
/// was. Throws WriteError: "cannot write PATH: REASON (STEP)", REASON being strerror.
void WriteFileAtomically(const std::filesystem::path& path,
                         std::initializer_list<std::string_view> parts);
inline void WriteFileAtomically(const std::filesystem::path& path, std::string_view text) {
  WriteFileAtomically(path, {text});
}

/// Writes all `size` bytes at `data` to the file descriptor `fd`, retrying short writes and
/// EINTR. Returns 0, or the errno of the write that failed (bytes before it may have been
/// written: the caller undoes them).
int WriteAll(int fd, const char* data, std::size_t size);

}  // namespace swarm::runfiles
