#pragma once
/// How the orchestrator starts a process on a host of a run on several hosts (`hosts:`,
/// core/config/hosts_config.hpp). The launcher is a command-line prefix; the supervisor forks and
/// execs the prefixed command as it does a local one, with the same log file, restart policy and
/// PR_SET_PDEATHSIG:
///   - local: no prefix.
///   - netns: `ip netns exec NS program args...`. ip enters the namespace and execs the program,
///     so the pid the supervisor holds is the program's, and signals, the death signal and exit
///     status are the program's own. The environment (CYCLONEDDS_URI) passes through.
///   - ssh: `ssh -tt -o BatchMode=yes [user@]machine 'env CYCLONEDDS_URI=... program args...'`.
///     ssh does not forward the environment, so it goes into the remote command, every word
///     shell-quoted. -tt gives the remote command a terminal: when the local ssh ends (the
///     supervisor's SIGTERM or SIGKILL, or its death signal), the remote side loses the terminal
///     and its process gets SIGHUP. Its output comes back through ssh into the local log file
///     (with CR LF line ends, from the terminal). Restart arguments are appended to the ssh
///     command line, which the remote shell joins to the command.
/// Every host must see the run folder and the binaries at the same paths (docs/architecture.md
/// "Several hosts").

#include <filesystem>
#include <string>
#include <vector>

#include "core/config/hosts_config.hpp"
#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

/// `name` found in PATH or in /usr/sbin, /sbin, /usr/bin, /bin (ip lives in sbin, which a
/// user's PATH may lack); empty if none is executable.
std::filesystem::path FindProgram(const std::string& name);

/// The launcher's prefix for `host`: empty for local. `interactive` adds ssh's -tt (the run's
/// processes; a probe needs none). Throws std::runtime_error if ip or ssh is not installed.
std::vector<std::string> LauncherPrefix(const core::config::HostConfig& host, bool interactive);

/// `word` quoted for a POSIX shell: in single quotes, each ' written as '\''.
std::string ShellQuote(const std::string& word);

/// `spec` as started through `host`'s launcher (see above); unchanged for a local host.
ProcessSpec OnHost(const core::config::HostConfig& host, ProcessSpec spec);

}  // namespace swarm::orchestrator
