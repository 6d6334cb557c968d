#pragma once
/// Before a run on several hosts starts anything: is every host there, and is its address its
/// own? A host that cannot be reached would otherwise show up as processes that crash at start
/// and a run that never gets discovered; an address the host does not have would leave DDS on
/// no interface at all.
///   - The local host: a UDP socket can be bound to its address on this machine.
///   - Every other host: `true` run through its launcher (host_launch.hpp) ends with status 0
///     within the timeout, and `ip -4 -o addr show` run through it lists the address.

#include <chrono>
#include <string>
#include <vector>

#include "core/config/hosts_config.hpp"

namespace swarm::orchestrator {

struct BoundedResult {
  int exit_code{-1};  ///< exit status; -signal if killed by one; -1 if it could not start
  bool timed_out{false};  ///< it ran past the timeout and was killed (SIGKILL, by pid)
  std::string output;     ///< stdout and stderr
};

/// Runs `argv` (argv[0] a path) with stdin from /dev/null, at most `timeout`.
BoundedResult RunBounded(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

/// How long a probe of one host may take.
inline constexpr std::chrono::milliseconds kHostProbeTimeout{15000};

/// Probes every host of `hosts` as above. Throws runfiles::ConfigError(config_file,
/// "hosts.machines[i]", "host 'NAME' ...") for the first one that fails.
void ProbeHosts(const core::config::HostsConfig& hosts, const std::string& config_file);

}  // namespace swarm::orchestrator
