#include "orchestrator/network_isolation.hpp"

#include <net/if.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swarm::orchestrator {

namespace {

// Brings `lo` up in the current namespace (a new namespace starts with it down). Returns "" or
// the reason it failed.
std::string LoopbackUp() {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return std::string("socket: ") + std::strerror(errno);
  ifreq request{};
  std::strncpy(request.ifr_name, "lo", IFNAMSIZ - 1);
  std::string error;
  if (ioctl(fd, SIOCGIFFLAGS, &request) != 0) {
    error = std::string("SIOCGIFFLAGS lo: ") + std::strerror(errno);
  } else {
    request.ifr_flags = static_cast<short>(request.ifr_flags | IFF_UP | IFF_RUNNING);
    if (ioctl(fd, SIOCSIFFLAGS, &request) != 0) {
      error = std::string("SIOCSIFFLAGS lo: ") + std::strerror(errno);
    }
  }
  close(fd);
  return error;
}

}  // namespace

IsolationOutcome IsolateNetwork(core::config::NetworkIsolation mode) {
  using core::config::NetworkIsolation;
  if (mode == NetworkIsolation::kOff) return {false, "off (runtime.network_isolation)"};
  if (unshare(CLONE_NEWNET) != 0) {
    const std::string why = std::string("unshare(CLONE_NEWNET): ") + std::strerror(errno);
    if (mode == NetworkIsolation::kRequired) {
      throw std::runtime_error("network isolation is required and failed: " + why);
    }
    return {false, "host network namespace (" + why + ")"};
  }
  // In the new namespace with lo down nothing could talk at all: that cannot fall back.
  if (const std::string why = LoopbackUp(); !why.empty()) {
    throw std::runtime_error("network isolation failed: " + why);
  }
  return {true, "private network namespace"};
}

}  // namespace swarm::orchestrator
