#include "idl/domain_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace swarm::wire {

namespace {

// Returns an open fd holding the lock, or -1 when another process holds it.
int TryLock(const std::filesystem::path& lock_dir, int id) {
  const std::string path = (lock_dir / ("bnl-swarm-domain-" + std::to_string(id) + ".lock"));
  // O_CLOEXEC: the children must not inherit the claim, or a surviving child would keep it.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error("DomainClaim: cannot open " + path);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

DomainClaim::DomainClaim(int domain_id, int first_auto, const std::filesystem::path& lock_dir) {
  if (domain_id > kMaxDomainId) {
    throw std::invalid_argument("DomainClaim: domain id must be <= " +
                                std::to_string(kMaxDomainId));
  }
  if (domain_id >= 0) {
    fd_ = TryLock(lock_dir, domain_id);
    if (fd_ < 0) {
      throw std::runtime_error("DomainClaim: domain id " + std::to_string(domain_id) +
                               " is in use by another run");
    }
    domain_id_ = domain_id;
    return;
  }
  if (first_auto < 0 || first_auto > kMaxDomainId) {
    throw std::invalid_argument("DomainClaim: first_auto out of range");
  }
  for (int id = first_auto; id <= kMaxDomainId; ++id) {
    fd_ = TryLock(lock_dir, id);
    if (fd_ >= 0) {
      domain_id_ = id;
      return;
    }
  }
  throw std::runtime_error("DomainClaim: every domain id is in use");
}

DomainClaim::~DomainClaim() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace swarm::wire
