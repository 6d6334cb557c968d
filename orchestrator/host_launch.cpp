#include "orchestrator/host_launch.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace swarm::orchestrator {

namespace fs = std::filesystem;
using core::config::HostLauncher;

fs::path FindProgram(const std::string& name) {
  std::string dirs;
  if (const char* path = std::getenv("PATH")) dirs = path;
  dirs += ":/usr/sbin:/sbin:/usr/bin:/bin";
  for (std::size_t at = 0; at <= dirs.size();) {
    const std::size_t colon = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = dirs.substr(at, colon - at);
    at = colon + 1;
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

namespace {

std::string Required(const std::string& program, const core::config::HostConfig& host) {
  const fs::path found = FindProgram(program);
  if (found.empty()) {
    throw std::runtime_error("host '" + host.name + "' is started through " + program +
                             ", which is not installed here");
  }
  return found.string();
}

}  // namespace

std::vector<std::string> LauncherPrefix(const core::config::HostConfig& host, bool interactive) {
  switch (host.launcher) {
    case HostLauncher::kLocal:
      return {};
    case HostLauncher::kNetns:
      return {Required("ip", host), "netns", "exec", host.target};
    case HostLauncher::kSsh: {
      std::vector<std::string> argv = {Required("ssh", host)};
      if (interactive) argv.push_back("-tt");
      argv.insert(argv.end(), {"-o", "BatchMode=yes", "-o", "ConnectTimeout=10", host.target});
      return argv;
    }
  }
  return {};
}

std::string ShellQuote(const std::string& word) {
  std::string out = "'";
  for (char c : word) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

ProcessSpec OnHost(const core::config::HostConfig& host, ProcessSpec spec) {
  if (host.launcher == HostLauncher::kLocal) return spec;
  std::vector<std::string> argv = LauncherPrefix(host, /*interactive=*/true);
  if (host.launcher == HostLauncher::kNetns) {
    argv.insert(argv.end(), spec.argv.begin(), spec.argv.end());
  } else {
    std::string command = "env";
    // (Appended in two steps: " " + ... makes GCC 12 warn falsely, -Wrestrict.)
    for (const std::string& word : spec.extra_env) {
      command += ' ';
      command += ShellQuote(word);
    }
    for (const std::string& word : spec.argv) {
      command += ' ';
      command += ShellQuote(word);
    }
    argv.push_back(command);
    spec.extra_env.clear();
  }
  spec.argv = std::move(argv);
  return spec;
}

}  // namespace swarm::orchestrator
