#pragma once
/// One run per run folder: a `swarm run`, `swarm eval` or `swarm run --resume` holds an exclusive
/// flock(2) on <run folder>/.swarm.lock for its whole lifetime and writes its pid into that file,
/// so that a second run into the same folder is refused and can name the holder. The kernel
/// releases the lock when the holder ends, however it ends (kill -9 included): the file stays
/// behind and means nothing once no process holds it.
///
/// The lock is only ever taken for real (never probed and dropped), so two runs racing for one
/// folder always end with exactly one holder. The descriptor is close-on-exec: the run's child
/// processes never inherit the lock.

#include <sys/types.h>

#include <filesystem>
#include <stdexcept>

namespace swarm::orchestrator {

/// Name of the lock file inside a run folder.
inline constexpr const char* kRunFolderLockName = ".swarm.lock";

/// A run folder that another process holds. what() names the folder and the holder's pid (or
/// says that the pid is not known yet: the holder has taken the lock and not yet written it).
class RunFolderBusy : public std::runtime_error {
 public:
  RunFolderBusy(const std::filesystem::path& dir, pid_t holder);  ///< holder 0: not known
  pid_t Holder() const { return holder_; }

 private:
  pid_t holder_;
};

class RunFolderLock {
 public:
  RunFolderLock() = default;  ///< holds nothing yet
  ~RunFolderLock();           ///< closes the lock file, which releases the lock
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

  /// Takes the lock of the existing folder `dir` and writes this process's pid into the lock
  /// file. With `create` false it only tries when the lock file exists already and creates
  /// nothing (a missing folder or lock file, or a `dir` that is no folder, holds no lock); with
  /// `create` true it creates the lock file when missing. Does nothing when this object holds
  /// `dir` already. Throws RunFolderBusy when another process holds it; std::runtime_error when
  /// the lock file cannot be opened or written, std::logic_error when this object holds another
  /// folder.
  void Take(const std::filesystem::path& dir, bool create);
  /// Whether this object holds a folder's lock.
  bool Held() const { return fd_ >= 0; }

 private:
  int fd_{-1};
  std::filesystem::path dir_;
};

}  // namespace swarm::orchestrator
