#include "idl/files/agent_progress.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace swarm::runfiles {

namespace {

std::uint64_t Encode(TickPosition t) {
  return (std::uint64_t(static_cast<std::uint32_t>(t.episode)) + 1) << 32 |
         static_cast<std::uint32_t>(t.tick);
}

}  // namespace

ProgressBeacon::ProgressBeacon(const std::filesystem::path& path) {
  const auto fail = [&](const char* step) {
    error_ = "cannot write " + path.string() + ": " + std::strerror(errno) + " (" + step + ")";
  };
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    fail("open");
    return;
  }
  const std::uint64_t none = 0;
  void* map = MAP_FAILED;
  if (::pwrite(fd, &none, sizeof none, 0) != static_cast<ssize_t>(sizeof none)) {
    fail("write");
  } else {
    map = ::mmap(nullptr, sizeof none, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (map == MAP_FAILED) fail("mmap");
  }
  ::close(fd);  // the mapping keeps the file
  if (map != MAP_FAILED) word_ = static_cast<std::uint64_t*>(map);
}

ProgressBeacon::~ProgressBeacon() {
  if (word_ != nullptr) ::munmap(word_, sizeof *word_);
}

void ProgressBeacon::Answered(TickPosition tick) {
  if (word_ == nullptr) return;
  std::atomic_ref<std::uint64_t>(*word_).store(Encode(tick), std::memory_order_relaxed);
}

std::optional<TickPosition> ReadProgress(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::uint64_t word = 0;
  const ssize_t got = ::pread(fd, &word, sizeof word, 0);
  ::close(fd);
  if (got != static_cast<ssize_t>(sizeof word) || word == 0) return std::nullopt;
  return TickPosition{static_cast<int>((word >> 32) - 1), static_cast<int>(word & 0xFFFFFFFFu)};
}

}  // namespace swarm::runfiles
