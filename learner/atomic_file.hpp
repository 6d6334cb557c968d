#pragma once
/// Replacing a file so that a crash or a failed write leaves either the old file or the new one,
/// never half of one: the bytes go to `<path>.tmp` in the same folder, are fsynced, and the
/// temporary file is renamed over `path`; then the folder is fsynced so the rename is on disk.

#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace swarm::learner {

/// A file that could not be written. what() names the file and the reason (strerror of errno):
/// "cannot write /run/checkpoints/learner.ckpt: No space left on device (writing
/// /run/checkpoints/learner.ckpt.tmp)".
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes the concatenation of `parts` to `path` atomically (file comment), creating its folder
/// if needed. Throws FileWriteError on any failure (create, write, fsync, close, rename); the
/// temporary file is removed and whatever was at `path` before is left as it was.
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::vector<std::string_view>& parts);

}  // namespace swarm::learner
