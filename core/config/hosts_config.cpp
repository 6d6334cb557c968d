#include "core/config/hosts_config.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <string>

namespace swarm::core::config {

namespace {

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
}

bool IsName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), IsNameChar);
}

// Dotted-quad IPv4 ("10.231.0.2"): four decimal parts 0..255, no leading zeros; writes the
// first part to *first.
bool ParseIpv4(const std::string& s, int* first) {
  int parts = 0;
  std::size_t at = 0;
  while (parts < 4) {
    std::size_t end = at;
    while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end])) != 0) ++end;
    const std::size_t digits = end - at;
    if (digits == 0 || digits > 3 || (digits > 1 && s[at] == '0')) return false;
    const int value = std::stoi(s.substr(at, digits));
    if (value > 255) return false;
    if (parts == 0) *first = value;
    ++parts;
    if (parts < 4) {
      if (end >= s.size() || s[end] != '.') return false;
      at = end + 1;
    } else {
      at = end;
    }
  }
  return at == s.size();
}

std::string Entry(std::size_t i) { return "hosts.machines[" + std::to_string(i) + "]"; }

void CheckHost(const HostConfig& h, std::size_t i, ConfigIssues* issues) {
  const std::string at = Entry(i);
  if (!IsName(h.name)) {
    issues->push_back({at + ".name", "must be letters, digits, '_', '.' or '-', got '" + h.name +
                                         "'"});
  }
  int first = 0;
  if (!ParseIpv4(h.address, &first)) {
    issues->push_back(
        {at + ".address", "must be an IPv4 address such as 10.231.0.2, got '" + h.address + "'"});
  } else if (first == 0 || first >= 224 || h.address == "255.255.255.255") {
    issues->push_back({at + ".address", "must be a unicast address (not 0.x, multicast or "
                                        "broadcast), got '" + h.address + "'"});
  }
  if (h.launcher == HostLauncher::kLocal) {
    if (!h.target.empty()) {
      issues->push_back({at + ".target", "must be empty for launcher local"});
    }
    return;
  }
  const std::string launcher(HostLauncherName(h.launcher));
  if (h.target.empty()) {
    issues->push_back({at + ".target", "launcher " + launcher + " needs a target (" +
                                           (h.launcher == HostLauncher::kSsh
                                                ? "the ssh destination, [user@]machine"
                                                : "the network namespace's name") +
                                           ")"});
  } else if (h.target.front() == '-' ||
             !std::all_of(h.target.begin(), h.target.end(),
                          [](char c) { return IsNameChar(c) || c == '@' || c == ':'; })) {
    issues->push_back({at + ".target", "must be a name ([user@]machine or a namespace), got '" +
                                           h.target + "'"});
  }
}

// Every robot on exactly one host, and every agent process's robots on one host.
void CheckRobots(const HostsConfig& hosts, int robots, int k, ConfigIssues* issues) {
  std::vector<int> host_of(static_cast<std::size_t>(std::max(robots, 0)), -1);
  for (std::size_t i = 0; i < hosts.machines.size(); ++i) {
    for (int r : hosts.machines[i].robots) {
      const std::string at = Entry(i) + ".robots";
      if (r < 0 || r >= robots) {
        issues->push_back({at, "robot " + std::to_string(r) + " is not in the scenario (robots "
                               "0.." + std::to_string(robots - 1) + ")"});
        continue;
      }
      int& placed = host_of[static_cast<std::size_t>(r)];
      if (placed >= 0) {
        issues->push_back({at, "robot " + std::to_string(r) + " is placed twice (also on '" +
                                   hosts.machines[static_cast<std::size_t>(placed)].name + "')"});
        continue;
      }
      placed = static_cast<int>(i);
    }
  }
  for (int r = 0; r < robots; ++r) {
    if (host_of[static_cast<std::size_t>(r)] < 0) {
      issues->push_back({"hosts.machines", "robot " + std::to_string(r) +
                                               " is placed on no host (list it in one host's "
                                               "robots)"});
      return;
    }
  }
  if (k < 1) return;
  for (int r = 0; r < robots; ++r) {
    const int first = r - r % k;
    const int a = host_of[static_cast<std::size_t>(first)];
    const int b = host_of[static_cast<std::size_t>(r)];
    if (a != b) {
      issues->push_back(
          {Entry(static_cast<std::size_t>(b)) + ".robots",
           "robot " + std::to_string(r) + " shares an agent process with robot " +
               std::to_string(first) + " (deployment.robots_per_process " + std::to_string(k) +
               "), which is on '" + hosts.machines[static_cast<std::size_t>(a)].name + "'"});
      return;
    }
  }
}

void CheckPlacement(const HostsConfig& hosts, const std::string& field, const std::string& name,
                    bool required, ConfigIssues* issues) {
  if (name.empty()) {
    if (required) issues->push_back({field, "must name the host of hosts.machines it runs on"});
    return;
  }
  if (HostIndex(hosts, name) < 0) {
    issues->push_back({field, "no host named '" + name + "' in hosts.machines"});
  }
}

}  // namespace

std::optional<HostLauncher> HostLauncherFromName(std::string_view name) {
  if (name == "local") return HostLauncher::kLocal;
  if (name == "ssh") return HostLauncher::kSsh;
  if (name == "netns") return HostLauncher::kNetns;
  return std::nullopt;
}

std::string_view HostLauncherName(HostLauncher launcher) {
  switch (launcher) {
    case HostLauncher::kLocal:
      return "local";
    case HostLauncher::kSsh:
      return "ssh";
    case HostLauncher::kNetns:
      return "netns";
  }
  return "local";
}

int HostIndex(const HostsConfig& hosts, std::string_view name) {
  for (std::size_t i = 0; i < hosts.machines.size(); ++i) {
    if (hosts.machines[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int LocalHostIndex(const HostsConfig& hosts) {
  for (std::size_t i = 0; i < hosts.machines.size(); ++i) {
    if (hosts.machines[i].launcher == HostLauncher::kLocal) return static_cast<int>(i);
  }
  return -1;
}

ConfigIssues ValidateHosts(const HostsConfig& hosts, int robots, int robots_per_process) {
  ConfigIssues issues;
  if (!IsMultiHost(hosts)) {
    for (const auto& [field, value] : {std::pair{"hosts.world", &hosts.world},
                                       std::pair{"hosts.learner", &hosts.learner}}) {
      if (!value->empty()) {
        issues.push_back({field, "names host '" + *value + "', but hosts.machines is empty"});
      }
    }
    return issues;
  }
  std::map<std::string, std::size_t> names;
  std::map<std::string, std::size_t> addresses;
  int local = 0;
  for (std::size_t i = 0; i < hosts.machines.size(); ++i) {
    const HostConfig& h = hosts.machines[i];
    CheckHost(h, i, &issues);
    if (const auto [it, fresh] = names.emplace(h.name, i); !fresh) {
      issues.push_back({Entry(i) + ".name", "'" + h.name + "' is the name of " +
                                                Entry(it->second) + " too"});
    }
    if (const auto [it, fresh] = addresses.emplace(h.address, i); !fresh) {
      issues.push_back({Entry(i) + ".address", h.address + " is the address of '" +
                                                   hosts.machines[it->second].name + "' too"});
    }
    if (h.launcher == HostLauncher::kLocal) ++local;
  }
  if (local != 1) {
    issues.push_back({"hosts.machines", "exactly one host must have launcher local (the "
                                        "orchestrator's own machine); found " +
                                            std::to_string(local)});
  }
  CheckPlacement(hosts, "hosts.world", hosts.world, /*required=*/true, &issues);
  CheckPlacement(hosts, "hosts.learner", hosts.learner, /*required=*/false, &issues);
  CheckRobots(hosts, robots, robots_per_process, &issues);
  return issues;
}

}  // namespace swarm::core::config
