#pragma once
/// Claims a DDS domain id for one run, so concurrent runs on one host never see each other
/// (DDS.md: one run, one domain). The claim is an exclusive flock on
/// <lock_dir>/bnl-swarm-domain-<id>.lock held for the lifetime of the object; the kernel drops
/// it when the process dies, even by kill -9, so a crashed run never leaks a domain.

#include <filesystem>

namespace swarm::wire {

/// Cyclone domain ids: 0..230 (ports 7400 + 250 * id + ... must stay below 65536).
inline constexpr int kMaxDomainId = 230;

class DomainClaim {
 public:
  /// Claims `domain_id` (0..kMaxDomainId) or, when domain_id < 0, the first free id in
  /// [first_auto, kMaxDomainId]. Throws std::runtime_error when the requested id is taken or no
  /// id is free, std::invalid_argument for an id out of range.
  explicit DomainClaim(int domain_id, int first_auto = 1,
                       const std::filesystem::path& lock_dir = "/tmp");
  ~DomainClaim();
  DomainClaim(const DomainClaim&) = delete;
  DomainClaim& operator=(const DomainClaim&) = delete;

  int DomainId() const { return domain_id_; }

 private:
  int fd_{-1};
  int domain_id_{-1};
};

}  // namespace swarm::wire
