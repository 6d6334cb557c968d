#include "idl/files/file_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace swarm::runfiles {

namespace fs = std::filesystem;

WriteError::WriteError(const fs::path& file, int error_number)
    : std::runtime_error("cannot write " + file.string() + ": " + std::strerror(error_number)) {}

WriteError::WriteError(const fs::path& file, int error_number, const std::string& step)
    : std::runtime_error("cannot write " + file.string() + ": " + std::strerror(error_number) +
                         " (" + step + ")") {}

WriteError::WriteError(const std::string& message) : std::runtime_error(message) {}

int WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

void WriteFileAtomically(const fs::path& path, std::initializer_list<std::string_view> parts) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw WriteError(path, ec.value(), "creating the folder " + dir.string());
  fs::path tmp = path;
  tmp += ".tmp";
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(path, errno, "creating " + tmp.string());
  int error = 0;
  std::string step = "writing " + tmp.string();
  for (std::string_view part : parts) {
    if (error == 0) error = WriteAll(fd, part.data(), part.size());
  }
  if (error == 0 && fsync(fd) != 0) {
    error = errno;
    step = "fsync of " + tmp.string();
  }
  // close() can report a deferred write error (NFS, quota): it counts as one.
  if (close(fd) != 0 && error == 0) {
    error = errno;
    step = "closing " + tmp.string();
  }
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = errno;
    step = "renaming " + tmp.string();
  }
  if (error != 0) {
    unlink(tmp.c_str());
    throw WriteError(path, error, step);
  }
  const int dir_fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) throw WriteError(path, errno, "opening the folder " + dir.string());
  const int synced = fsync(dir_fd) == 0 ? 0 : errno;
  close(dir_fd);
  if (synced != 0) throw WriteError(path, synced, "fsync of the folder " + dir.string());
}

}  // namespace swarm::runfiles
