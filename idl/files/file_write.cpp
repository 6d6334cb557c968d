#include "idl/files/file_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace swarm::runfiles {

namespace fs = std::filesystem;

WriteError::WriteError(const fs::path& file, int error_number)
    : std::runtime_error("cannot write " + file.string() + ": " + std::strerror(error_number)) {}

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

void WriteFileAtomically(const fs::path& path, std::string_view text) {
  fs::path tmp = path;
  tmp += ".tmp";
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(path, errno);
  int error = WriteAll(fd, text.data(), text.size());
  // close() can report a deferred write error (NFS, quota): it counts as one.
  if (close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    unlink(tmp.c_str());
    throw WriteError(path, error);
  }
}

}  // namespace swarm::runfiles
