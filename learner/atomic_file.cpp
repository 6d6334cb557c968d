#include "learner/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace swarm::learner {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void Fail(const fs::path& path, int error, const std::string& step) {
  throw FileWriteError("cannot write " + path.string() + ": " + std::strerror(error) + " (" +
                       step + ")");
}

// Writes every byte of `data` to `fd`; returns 0 or the errno of the failure (a full disk
// can also show as a short write, reported as ENOSPC).
int WriteAll(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

void WriteFileAtomically(const fs::path& path, const std::vector<std::string_view>& parts) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) Fail(path, ec.value(), "creating the folder " + dir.string());
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, errno, "creating " + tmp.string());
  int error = 0;
  std::string step = "writing " + tmp.string();
  for (std::string_view part : parts) {
    if (error == 0) error = WriteAll(fd, part);
  }
  if (error == 0 && ::fsync(fd) != 0) {
    error = errno;
    step = "fsync of " + tmp.string();
  }
  if (::close(fd) != 0 && error == 0) {
    error = errno;
    step = "closing " + tmp.string();
  }
  if (error == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) {
    error = errno;
    step = "renaming " + tmp.string();
  }
  if (error != 0) {
    ::unlink(tmp.c_str());
    Fail(path, error, step);
  }
  // The rename itself must reach the disk too.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) Fail(path, errno, "opening the folder " + dir.string() + " to fsync it");
  const int synced = ::fsync(dir_fd) == 0 ? 0 : errno;
  ::close(dir_fd);
  if (synced != 0) Fail(path, synced, "fsync of the folder " + dir.string());
}

}  // namespace swarm::learner
