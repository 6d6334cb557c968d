#pragma once
/// A DDS run on several hosts (the config section `hosts:`, issue 9): named hosts, each with its
/// own IPv4 address and a launcher, and where the world, the learner and every robot run.
/// Without the section (hosts.machines empty) the run is on this machine over loopback, as
/// before. The orchestrator starts every process through its host's launcher
/// (orchestrator/host_launch.hpp); each process binds DDS to its host's address and lists every
/// host's address as a discovery peer (idl/cyclone_config.hpp): the peer list of a host is the
/// addresses of all hosts, derived, never typed.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config_issue.hpp"

namespace swarm::core::config {

/// How the orchestrator starts a host's processes.
enum class HostLauncher {
  kLocal,  ///< the orchestrator's own machine: fork and exec
  kSsh,    ///< another machine: `ssh TARGET command` (non-interactive, key-based login)
  kNetns,  ///< a Linux network namespace of this machine: `ip netns exec TARGET command`
};

std::optional<HostLauncher> HostLauncherFromName(std::string_view name);
std::string_view HostLauncherName(HostLauncher launcher);

struct HostConfig {
  std::string name;     ///< [A-Za-z0-9_.-]+, unique
  std::string address;  ///< IPv4 unicast address of the host, unique; DDS binds to it
  HostLauncher launcher{HostLauncher::kLocal};
  /// ssh: the destination ([user@]machine); netns: the namespace name; local: empty.
  std::string target;
  /// Robot ids (0-based, scenario order) whose agents run on this host.
  std::vector<int> robots;
};

struct HostsConfig {
  std::string world;    ///< the world's host (required with machines)
  std::string learner;  ///< the learner's host; empty: the world's
  std::vector<HostConfig> machines;  ///< empty: one host, loopback (no `hosts:` section)
};

/// True when the run spans named hosts (hosts.machines is not empty).
inline bool IsMultiHost(const HostsConfig& hosts) { return !hosts.machines.empty(); }

/// Index in hosts.machines of the host named `name`, or -1.
int HostIndex(const HostsConfig& hosts, std::string_view name);
/// Index of the orchestrator's own host (launcher local), or -1.
int LocalHostIndex(const HostsConfig& hosts);

/// The placement rules that cross fields (ranges and sizes are in the schema): unique names and
/// addresses, IPv4 unicast addresses, a target for every ssh and netns host and none for a
/// local one, exactly one local host, world and learner naming hosts, every robot of the
/// scenario (`robots` of them) placed exactly once, and no agent process of
/// `robots_per_process` robots split over two hosts. Paths start with "hosts.".
ConfigIssues ValidateHosts(const HostsConfig& hosts, int robots, int robots_per_process);

}  // namespace swarm::core::config
