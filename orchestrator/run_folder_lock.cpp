#include "orchestrator/run_folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <string>

namespace swarm::orchestrator {

namespace {

std::string BusyMessage(const std::filesystem::path& dir, pid_t holder) {
  const std::string who = holder > 0 ? "swarm process " + std::to_string(holder)
                                     : "another swarm process (pid not written yet)";
  return dir.string() + ": run folder in use by " + who + "; wait for it to end or stop it";
}

// The pid written in an open lock file, or 0 when it holds none (yet).
pid_t ReadHolder(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof(text) - 1, 0);
  if (n <= 0) return 0;
  pid_t pid = 0;
  const std::from_chars_result parsed = std::from_chars(text, text + n, pid);
  return parsed.ec == std::errc() && pid > 0 ? pid : 0;
}

void WritePid(int fd, const std::filesystem::path& path) {
  const std::string text = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) != 0 ||
      pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    throw std::runtime_error("cannot write the lock file " + path.string() + ": " +
                             std::strerror(errno));
  }
}

}  // namespace

RunFolderBusy::RunFolderBusy(const std::filesystem::path& dir, pid_t holder)
    : std::runtime_error(BusyMessage(dir, holder)), holder_(holder) {}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) close(fd_);
}

void RunFolderLock::Take(const std::filesystem::path& dir, bool create) {
  if (Held()) {
    if (dir != dir_) throw std::logic_error("RunFolderLock: holds " + dir_.string() + " already");
    return;
  }
  const std::filesystem::path path = dir / kRunFolderLockName;
  const int flags = O_RDWR | O_CLOEXEC | (create ? O_CREAT : 0);
  const int fd = open(path.c_str(), flags, 0644);
  if (fd < 0) {
    // Without `create`, a missing folder or lock file (or a path that is no folder) is free.
    if (!create && (errno == ENOENT || errno == ENOTDIR)) return;
    throw std::runtime_error("cannot open the lock file " + path.string() + ": " +
                             std::strerror(errno));
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const pid_t holder = ReadHolder(fd);
    close(fd);
    if (error == EWOULDBLOCK) throw RunFolderBusy(dir, holder);
    throw std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(error));
  }
  try {
    WritePid(fd, path);
  } catch (...) {
    close(fd);
    throw;
  }
  fd_ = fd;
  dir_ = dir;
}

}  // namespace swarm::orchestrator
